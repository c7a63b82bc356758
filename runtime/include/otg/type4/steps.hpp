// Type IV Steps 1 and 2 of one DOF. Like type2/steps.hpp, every function takes a *tree set*
// (tree_set.hpp) so that the verifier can substitute trees: Step 1 (step1.hpp), Step 2
// (step2.hpp), its retries at the synchronization time (step2_synced.hpp), retiming (retime.hpp).
#pragma once

#include <otg/type4/retime.hpp>
#include <otg/type4/step1.hpp>
#include <otg/type4/step2.hpp>
#include <otg/type4/step2_synced.hpp>
#include <otg/type4/tree_set.hpp>

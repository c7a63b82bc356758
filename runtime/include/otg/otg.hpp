// otg — online trajectory generation. Include this one header.
#pragma once

#include <otg/calculator.hpp>
#include <otg/generator.hpp>
#include <otg/parameters.hpp>
#include <otg/result.hpp>
#include <otg/trajectory.hpp>

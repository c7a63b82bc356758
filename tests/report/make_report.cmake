# Writes a small verification report into OUT with the otg binary OTG (sources in SOURCE).
execute_process(COMMAND ${OTG} verify --samples 2000 --quiet --output ${OUT}.json
                RESULT_VARIABLE rc)
if(rc GREATER 1)
  message(FATAL_ERROR "otg verify failed (${rc})")
endif()
execute_process(COMMAND ${OTG} report html ${OUT}.json --output ${OUT} --source-root ${SOURCE}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "otg report html failed (${rc})")
endif()

grainsweep_add_test(NAME test_protocols_preparation LABEL unit
  LIBS grainsweep_protocols SOURCES test_preparation.cpp)
grainsweep_add_test(NAME test_protocols_cycles LABEL unit
  LIBS grainsweep_protocols SOURCES test_cycles.cpp)
grainsweep_add_test(NAME test_protocols_ac_drive LABEL unit
  LIBS grainsweep_protocols SOURCES test_ac_drive.cpp)
grainsweep_add_test(NAME test_protocols_frequency_plan LABEL unit
  LIBS grainsweep_protocols SOURCES test_frequency_plan.cpp)

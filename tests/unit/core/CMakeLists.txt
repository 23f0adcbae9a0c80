# Unit tests of the core layer's header-only utilities.
grainsweep_add_test(NAME test_core LABEL unit LIBS grainsweep_core SOURCES
  test_field_list.cpp
)

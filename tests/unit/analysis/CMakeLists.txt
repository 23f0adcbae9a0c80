grainsweep_add_test(NAME test_analysis LABEL unit LIBS grainsweep_analysis SOURCES
  test_detrend.cpp
  test_sine_fit.cpp
  test_local_strain.cpp
  test_spectrum.cpp
  test_peaks.cpp
)

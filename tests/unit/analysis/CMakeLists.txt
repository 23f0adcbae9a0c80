# Unit tests of the analysis library: synthetic inputs with closed-form answers.
grainsweep_add_test(NAME test_analysis LABEL unit LIBS grainsweep_analysis SOURCES
  test_detrend.cpp
  test_sine_fit.cpp
  test_local_strain.cpp
  test_steady_state.cpp
  test_spectrum.cpp
  test_peaks.cpp
  test_onset.cpp
  test_mode_tracking.cpp
  test_softening.cpp
  test_hertz_scaling.cpp
  test_moduli.cpp
  test_power_law.cpp
  test_sound_speed.cpp
  test_json_table.cpp
  test_dependencies.cpp
)

accelcal_test(reference_seed
  SOURCES seed_table1_test.cpp seed_budget_test.cpp
  LIBS accelcal::fit accelcal::uncertainty accelcal::stats accelcal::io accelcal::seed)
accelcal_test(reference_uncertainty
  SOURCES gum_examples_test.cpp sensitivity_fd_test.cpp monte_carlo_reference_test.cpp
  LIBS accelcal::uncertainty)
accelcal_test(reference_fit SOURCES nist_strd_test.cpp LIBS accelcal::fit)
accelcal_test(reference_curvefit SOURCES gum_h3_test.cpp LIBS accelcal::analysis)

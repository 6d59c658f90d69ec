accelcal_test(reference_seed
  SOURCES seed_table1_test.cpp seed_budget_test.cpp
  LIBS accelcal::fit accelcal::uncertainty accelcal::stats accelcal::io)

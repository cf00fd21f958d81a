mn_add_test(test_twophase
  SOURCES test_config.cpp test_voids.cpp test_lifecycle.cpp test_rise.cpp test_conservation.cpp test_stability.cpp
  LIBS minnaert::sph
  LABELS twophase)

mn_add_test(test_twophase
  SOURCES test_config.cpp test_rise.cpp test_conservation.cpp test_stability.cpp test_entrainment.cpp
  LIBS minnaert::sph
  LABELS twophase)

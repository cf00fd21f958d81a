mn_add_test(test_bubbles
  SOURCES test_clustering.cpp test_tracking.cpp test_subgrid.cpp test_pipeline.cpp test_excitation.cpp
  LIBS minnaert::bubbles LABELS bubbles)

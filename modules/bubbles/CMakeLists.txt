# Bubbles: clustering of air particles, tracking, events, sub-grid bubbles.
mn_add_module(bubbles
  SOURCES
    src/CellGrid.cpp
    src/BubbleClusterer.cpp
    src/BubbleTracker.cpp
    src/SizeDistribution.cpp
    src/Entrainment.cpp
    src/SubgridBubbles.cpp
    src/EventAcoustics.cpp
    src/Excitation.cpp
    src/BubblesConfig.cpp
    src/BubblePipeline.cpp
    src/BubblesModule.cpp
  LIBS minnaert::acoustics)

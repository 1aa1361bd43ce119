add_subdirectory(c2g)
if(C2G_BUILD_TRAINING)
  add_subdirectory(c2g-train)
endif()

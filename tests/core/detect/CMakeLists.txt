floorwatch_cc_test(
  NAME detector_test
  SRCS detector_test.cc
  DEPS floorwatch::detect floorwatch::io
)
if(TARGET floorwatch_sim)
  floorwatch_cc_test(
    NAME detector_sim_test
    SRCS detector_sim_test.cc
    DEPS floorwatch::detect floorwatch::sim floorwatch::io
  )
endif()

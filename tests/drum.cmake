# The rotating drum (examples/drum/in.drum, tools/repose.py): label scene.  A drum of radius 16
# (278 discs), settled for 4000 steps, then turned faster than the example (omega 0.07) for
# 12000, with and without the attraction (range 0.005, kn range / m g ~ 25): no disc may leave
# the drum (a disc edge at most 0.05 beyond its radius: the overlap of a disc thrown at it), the
# angle of repose over the last 8000 steps must be above 5 degrees in both and the cohesive
# pile's steeper by at least 5 degrees; serially and on 2 ranks.
foreach(np 1 2)
  add_test(NAME scene_drum_repose_np${np} COMMAND ${Python3_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/drum/check_drum.py --workdir ${CMAKE_CURRENT_BINARY_DIR}/drum/np${np}
    --np ${np} --range 0.005 --var R 16 --var settle 4000 --var nrun 12000 --var omega 0.07
    --var dumpevery 500 --from-step 8000)
  set_tests_properties(scene_drum_repose_np${np} PROPERTIES
    ENVIRONMENT "${test_env};OMPI_MCA_mpi_yield_when_idle=1" LABELS scene TIMEOUT 1800)
endforeach()

# tests/host: the real-time runtime (queues, triple buffer, recorder, callback) and the
# real-time safety test with an allocation/lock interposer.
if(NOT TARGET msd_host)
  return()  # MSD_AREAS left out host
endif()
add_executable(host_tests
  test_spsc_queue.cpp
  test_triple_buffer.cpp
  test_snapshot_feed.cpp
  test_recorder.cpp
  test_terminal_command.cpp
  test_audio_engine.cpp
  test_osc_request.cpp
  test_osc_pool.cpp
  test_live_session.cpp
)
target_link_libraries(host_tests PRIVATE msd_host msd_fileformats GTest::gtest_main)
target_compile_definitions(host_tests PRIVATE MSD_HOST_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(host_tests DISCOVERY_TIMEOUT 30)

# Its own executable: it replaces malloc, operator new and pthread_mutex_lock process-wide.
add_executable(host_rt_safety test_rt_safety.cpp test_rt_flock.cpp test_rt_mpe.cpp
                              test_rt_threads.cpp rt_interpose.cpp)
target_link_libraries(host_rt_safety PRIVATE msd_host GTest::gtest_main ${CMAKE_DL_LIBS})
# msd_rt_probe in the dynamic symbol table: the tick's workers find it with dlsym
# (instruments/play/rt_probe.h's FindRtProbe), as they do in a preloaded run.
set_target_properties(host_rt_safety PROPERTIES ENABLE_EXPORTS ON)
target_compile_definitions(host_rt_safety PRIVATE MSD_HOST_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(host_rt_safety DISCOVERY_TIMEOUT 30)

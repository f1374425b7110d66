# host: the real-time runtime, above instruments (RtAudio stream, RtMidi input, lock-free queues, recorder).
add_library(msd_host STATIC
  audio_engine.cpp
  audio_stream.cpp
  midi_input.cpp
  recorder.cpp
  stop_signal.cpp
  terminal_command.cpp
  live_session.cpp
  live_doors.cpp
  osc_door.cpp
  headless_stream.cpp
  osc_request.cpp
  osc_stream.cpp
  osc_decoder.cpp
  osc_clock.cpp
  osc_timed_pool.cpp
  osc_receiver.cpp
  osc_sender.cpp
)
target_include_directories(msd_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_host
  PUBLIC msd_instruments msd_fileformats Threads::Threads
  PRIVATE PkgConfig::RTAUDIO PkgConfig::RTMIDI PkgConfig::LIBLO ${CMAKE_DL_LIBS})
if(TARGET PkgConfig::JACK)  # host/jack_stream.h: scenes of more than two channels under JACK
  target_sources(msd_host PRIVATE jack_stream.cpp)
  target_link_libraries(msd_host PRIVATE PkgConfig::JACK)
  target_compile_definitions(msd_host PRIVATE MSD_HAVE_JACK)
endif()
if(TARGET PkgConfig::ALSA)
  target_link_libraries(msd_host PRIVATE PkgConfig::ALSA)
  target_compile_definitions(msd_host PRIVATE MSD_HAVE_ALSA)
endif()

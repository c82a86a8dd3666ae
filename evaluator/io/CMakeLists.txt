# Log readers for post-mission analysis (track CSV, AIS CSV, MOOS-IvP alog).
# GeographicLib stays private: readers.h does not expose it.
roadtest_library(NAME io
  SRCS readers.h format.cc track_csv.cc track_csv_writer.h track_csv_writer.cc ais.cc alog.cc
       driver.h driver.cc
       internal/text.h internal/text.cc internal/local_frame.h
  PUBLIC_DEPS roadtest::eval roadtest::evaluation_report
  DEPS ${GeographicLib_LIBRARIES})
target_include_directories(roadtest_io SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})

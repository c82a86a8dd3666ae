# The proctor: scenarios (no DDS) and the DDS service.
find_package(OpenSSL 3 REQUIRED)
roadtest_library(NAME scenario SRCS scenario.cc kinematics.cc contact_pilot.cc PUBLIC_DEPS roadtest::eval
  DEPS OpenSSL::Crypto)
roadtest_library(NAME proctor SRCS proctor.cc PUBLIC_DEPS roadtest::scenario roadtest::idl)

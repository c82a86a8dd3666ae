# The proctor: scenarios (no DDS) and the DDS service.
roadtest_library(NAME scenario SRCS scenario.cc scenario_check.cc kinematics.cc contact_pilot.cc
  PUBLIC_DEPS roadtest::eval DEPS roadtest::sha256)
roadtest_library(NAME proctor SRCS proctor.cc PUBLIC_DEPS roadtest::scenario roadtest::idl
  DEPS roadtest::idl_state roadtest::io roadtest::log roadtest::files)

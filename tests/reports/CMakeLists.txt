# Unit tests of roadtest::reports (signing, profiles, verdicts, dossier files,
# keygen/verify commands). Golden files live in tests/reports/golden/.
foreach(unit signing profile verdict dossier commands)
  roadtest_test(NAME reports_${unit}_test SRCS ${unit}_test.cc
    DEPS roadtest::reports roadtest::report LABELS unit)
endforeach()

# roadtest::idl: generated types, topic names, QoS, partitions and a
# loopback-only round trip between two participants (needs 127.0.0.1/UDP).
roadtest_test(NAME idl_test SRCS idl_test.cc DEPS roadtest::idl LABELS integration)

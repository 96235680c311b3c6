# End-to-end runs of the host on scenario configs with assertions on outcomes:
# no collision, distance kept, rule-compliant first manoeuvre.
pel_add_gtest(e2e_closed_loop_test SOURCES e2e_test.cpp)
pel_add_gtest(e2e_distributed_test SOURCES distributed_test.cpp)

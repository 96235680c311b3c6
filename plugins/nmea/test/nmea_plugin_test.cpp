#include <gtest/gtest.h>
TEST(NmeaPlugin, Placeholder) {}

#pragma once
// EXPECT_CONTAINS(haystack, needle): a message contains a part, the whole message shown if not.
#include <gtest/gtest.h>

#include <string>

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "'" << (haystack) << "' lacks '" << (needle) << "'"

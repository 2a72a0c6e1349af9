#include "cottl/rules/translator.hpp"

#include <gtest/gtest.h>

TEST(translator, placeholder) { SUCCEED(); }

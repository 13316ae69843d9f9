// Helpers shared by the scene tests.
#pragma once

#include "capillary/core/error.h"
#include "capillary/core/scene.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace capillary::test {

// A valid domain on line 1, so that the lines a test appends start at line 2.
inline const std::string kDomain = "domain: {min: [0, 0, 0], max: [1, 1, 1], dx: 0.1}\n";

// The message of the Error that loading `yaml` throws ("" and a test failure if none).
inline std::string errorOf(const std::string& yaml, const std::vector<std::string>& overrides = {},
                           const std::string& source = "test.yaml") {
    try {
        loadSceneFromString(yaml, source, overrides);
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an Error, but this scene loaded:\n" << yaml;
    return "";
}

inline ::testing::AssertionResult contains(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

}  // namespace capillary::test

// Loading `yaml` fails with a message containing `where` ("test.yaml:LINE: key.path") and
// `what` (what was expected and found).
#define EXPECT_SCENE_ERROR(yaml, where, what)                          \
    do {                                                               \
        const std::string message_ = ::capillary::test::errorOf(yaml); \
        EXPECT_TRUE(::capillary::test::contains(message_, where));     \
        EXPECT_TRUE(::capillary::test::contains(message_, what));      \
    } while (0)

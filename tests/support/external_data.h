// What some tests read from outside the tree, where to find it, and what a test that skips without
// it says. README.md ("Tests that need files from outside the tree") lists the tests.
#pragma once

#include <filesystem>
#include <string>

namespace tauwalk::test_support {

// SteerSuite's public test cases (GPLv3 data, not in the tree): $TAUWALK_STEERSUITE_DIR when the
// test runs, else the folder CMake was configured with (TAUWALK_STEERSUITE_DIR when configuring,
// else ../shared/scenarios/steersuite beside the project). A relative path is taken from the
// project's folder.
std::filesystem::path SteerSuiteDir();

// One case, e.g. "double-squeeze.xml" or "dragon_age/brc100d-1Agent.xml".
std::filesystem::path SteerSuiteCase(const std::string& name);

// Why a test skips without SteerSuite's cases, and how to get them.
std::string NoSteerSuiteCases();

// The independent reference checker `name` (tracecheck.py, bvhcheck.py), in the tools folder of
// the project's shared folder: $TAUWALK_SHARED_DIR/tools when the test runs, else the shared folder
// configured (TAUWALK_SHARED_DIR when configuring, else ../shared beside the project).
std::filesystem::path ReferenceChecker(const std::string& name);

// Why a test skips without the reference checkers, and where they come from.
std::string NoReferenceChecker(const std::filesystem::path& checker);

}  // namespace tauwalk::test_support

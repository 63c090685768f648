// Every input kept in fuzz/regressions (found by the fuzz harnesses, or
// written by hand as the kind of input they look for) loads or is refused
// with orca::Error: no crash, no other exception.
#include "Loaders.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

std::vector<std::filesystem::path> inputs(const std::string& harness)
{
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(ORCA_FUZZ_REGRESSIONS) + "/" + harness))
        files.push_back(entry.path());
    return files;
}

std::string contents(const std::filesystem::path& path)
{
    std::ifstream file(path, std::ios::binary);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

} // namespace

TEST(FuzzRegressions, ConfigurationInputsLoadOrAreRefused)
{
    const auto files = inputs("configuration");
    ASSERT_GE(files.size(), 5u);
    for (const auto& file : files)
        EXPECT_NO_THROW(orca::fuzz::loadConfiguration(contents(file))) << file;
}

TEST(FuzzRegressions, UrdfInputsLoadOrAreRefused)
{
    const auto files = inputs("urdf");
    ASSERT_GE(files.size(), 5u);
    for (const auto& file : files)
        EXPECT_NO_THROW(orca::fuzz::loadUrdf(contents(file))) << file;
}

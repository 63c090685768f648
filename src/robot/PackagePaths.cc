#include <orca/robot/PackagePaths.h>

#include <orca/common/Error.h>

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace orca::robot {

namespace {

std::vector<std::string> splitPathList(const char* value)
{
    std::vector<std::string> entries;
    if (!value)
        return entries;
    std::stringstream stream(value);
    std::string entry;
    while (std::getline(stream, entry, ':'))
        if (!entry.empty())
            entries.push_back(entry);
    return entries;
}

/// Where liborca.so itself is: the wheel puts it in site-packages/orca/lib,
/// beside site-packages/cmeel.prefix.
fs::path libraryDirectory()
{
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&packageSearchRoots), &info) == 0 || !info.dli_fname)
        return {};
    return fs::absolute(info.dli_fname).parent_path();
}

} // namespace

std::vector<std::string> packageSearchRoots()
{
    std::vector<std::string> roots = splitPathList(std::getenv("ROS_PACKAGE_PATH"));
    for (const auto& prefix : splitPathList(std::getenv("AMENT_PREFIX_PATH")))
        roots.push_back((fs::path(prefix) / "share").string());
    std::vector<fs::path> shares;
    const fs::path lib = libraryDirectory();
    if (!lib.empty()) {
        shares.push_back(lib / ".." / ".." / "cmeel.prefix" / "share");
        shares.push_back(lib / ".." / "share");
    }
#ifdef ORCA_DEPENDENCIES_SHARE_DIR
    shares.emplace_back(ORCA_DEPENDENCIES_SHARE_DIR);
#endif
    for (const fs::path& share : shares) {
        std::error_code ec;
        const fs::path canonical = fs::weakly_canonical(share, ec);
        if (ec || !fs::is_directory(canonical))
            continue;
        roots.push_back(canonical.string());
        roots.push_back((canonical / "example-robot-data" / "robots").string());
    }
    return roots;
}

std::string resolvePackageUri(const std::string& uri)
{
    const std::string package_scheme = "package://";
    const std::string file_scheme = "file://";
    if (uri.rfind(file_scheme, 0) == 0)
        return uri.substr(file_scheme.size());
    if (uri.rfind(package_scheme, 0) != 0)
        return uri;

    const std::string rest = uri.substr(package_scheme.size());
    const auto slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string relative = slash == std::string::npos ? "" : rest.substr(slash + 1);
    const auto roots = packageSearchRoots();
    for (const auto& root : roots) {
        // A root holds packages, or is itself the package (as ROS allows).
        std::error_code ec;
        const fs::path inside = fs::path(root) / package;
        if (fs::is_directory(inside, ec))
            return (inside / relative).string();
        if (fs::path(root).filename() == package && fs::is_directory(root, ec))
            return (fs::path(root) / relative).string();
    }
    std::string searched;
    for (const auto& root : roots)
        searched += "\n  " + root;
    throw Error("cannot resolve '" + uri + "': package '" + package + "' not found in" +
                (searched.empty() ? std::string(" any directory (set ROS_PACKAGE_PATH)") : searched));
}

} // namespace orca::robot

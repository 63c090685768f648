# DAQP, a dual active-set solver for small dense QPs (MIT licence), built
# from the source archive PyPI serves for its Python package, whose csrc/
# holds the C library: fetched at configure time, its version and checksum
# pinned here. Without network access, point FETCHCONTENT_SOURCE_DIR_DAQP at
# an unpacked copy of the same archive.
#
# Defines orca_daqp, a static, position-independent library linked privately
# into liborca (its symbols stay inside it).
include(FetchContent)

set(ORCA_DAQP_VERSION 0.11.0)
FetchContent_Declare(daqp
  URL "https://files.pythonhosted.org/packages/c2/5d/6ae925a74c02e68a1356a49261dc42af98fa1cda75c16428e49cb7b1f0f9/daqp-${ORCA_DAQP_VERSION}.tar.gz"
  URL_HASH SHA256=2f27baf18d2acca14186498e651b34e0bed455627e777d3fd8ba655e7e40f920
  DOWNLOAD_EXTRACT_TIMESTAMP TRUE)
# The archive has no CMakeLists.txt at its top: this only downloads and unpacks.
FetchContent_MakeAvailable(daqp)

enable_language(C)
# DAQP's own lists of its sources (daqp_src, set in the including scope).
add_subdirectory("${daqp_SOURCE_DIR}/csrc/src" "${daqp_BINARY_DIR}/src")
add_library(orca_daqp STATIC ${daqp_src})
set_target_properties(orca_daqp PROPERTIES POSITION_INDEPENDENT_CODE ON C_STANDARD 99 C_VISIBILITY_PRESET hidden)
target_include_directories(orca_daqp SYSTEM PUBLIC "${daqp_SOURCE_DIR}/csrc/include")
# PROFILING gives DAQP its clock, which its time limit needs.
target_compile_definitions(orca_daqp PRIVATE PROFILING)
target_link_libraries(orca_daqp PRIVATE m)

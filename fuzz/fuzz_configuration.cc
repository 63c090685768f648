// libFuzzer harness of the YAML configuration loader (see Loaders.h).
#include "Loaders.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    orca::fuzz::loadConfiguration(std::string(reinterpret_cast<const char*>(data), size));
    return 0;
}

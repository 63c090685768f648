#pragma once

#include <string>
#include <vector>

namespace orca::common {

/// What the YAML reference says of a task or constraint type: a sentence on
/// what it is and each key its loader reads. The keys every task (or every
/// constraint) has are described once, by Factory::getCommonTaskKeys() and
/// getCommonConstraintKeys(); a test checks that the library's loaders read
/// exactly the keys their descriptions list.
struct TypeDescription {
    struct Key {
        std::string name;     ///< "friction_coeff"; "servo.kp" for a key of the map under `servo`
        std::string example;  ///< a value as YAML writes it, e.g. "0.8" or "[0.0, 0.0, 1.0]"
        std::string fallback; ///< what holds when the key is absent ("required" if it must be given)
        std::string meaning;
    };
    std::string summary;
    std::vector<Key> keys;
};

} // namespace orca::common

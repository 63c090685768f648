#include <orca/task/TaskState.h>

namespace orca::common {

const char* toString(TaskState state)
{
    switch (state) {
    case TaskState::Init: return "Init";
    case TaskState::Activating: return "Activating";
    case TaskState::Activated: return "Activated";
    case TaskState::Deactivating: return "Deactivating";
    case TaskState::Deactivated: return "Deactivated";
    case TaskState::Error: return "Error";
    }
    return "unknown";
}

} // namespace orca::common

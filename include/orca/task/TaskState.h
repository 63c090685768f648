#pragma once

namespace orca::common {

/// Lifecycle of a task or a constraint. Init until first activated;
/// Activating / Deactivating while the weight ramps (see TaskBase).
enum class TaskState { Init, Activating, Activated, Deactivating, Deactivated, Error };

const char* toString(TaskState state);

} // namespace orca::common

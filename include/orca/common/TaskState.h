#pragma once

// The header now lives at <orca/task/TaskState.h>.
#include <orca/task/TaskState.h>

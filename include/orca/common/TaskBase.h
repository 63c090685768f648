#pragma once

// The header now lives at <orca/task/TaskBase.h>.
#include <orca/task/TaskBase.h>

#pragma once

// The header now lives at <orca/controller/Controller.h>.
#include <orca/controller/Controller.h>

#pragma once

// The header now lives at <orca/controller/FallbackPolicy.h>.
#include <orca/controller/FallbackPolicy.h>

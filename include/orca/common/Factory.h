#pragma once

// This header now lives at orca/configuration/Factory.h.
#include <orca/configuration/Factory.h>

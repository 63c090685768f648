#pragma once

// This header now lives at orca/configuration/ConfigurationNode.h.
#include <orca/configuration/ConfigurationNode.h>

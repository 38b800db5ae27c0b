// SPDX-License-Identifier: GPL-2.0-or-later
// robot/ is interfaces and value types; this file gives the layer a library to link.
#include "vsrover/robot/state.h"

#include "vsrover/robot/interfaces.h"

#pragma once
// A lower layer reaching up: the layer check must refuse this tree.
#include "synthesis/synthesizer.h"

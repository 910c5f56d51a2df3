#pragma once
#include "bvh/clip.h"

// GL token values only: the reference links no GL library, it just speaks the same enums.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include "control/design.h"

#include "solver/Prototype.h"

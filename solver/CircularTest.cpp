#include "solver/CircularTest.h"

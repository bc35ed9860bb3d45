#include "solver/MonteCarlo.h"

#include "solver/CircularAnalysis.h"

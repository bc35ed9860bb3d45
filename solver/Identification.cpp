#include "solver/Identification.h"

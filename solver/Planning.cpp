#include "solver/Planning.h"

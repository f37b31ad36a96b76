// Fixture of the include-cycle check: delta only leads into the cycle, it is not on it.
#include "ompl_dirt/alpha/Alpha.h"

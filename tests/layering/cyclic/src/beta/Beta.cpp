// Fixture of the include-cycle check: the beta -> gamma edge comes from a source file.
#include "ompl_dirt/gamma/Gamma.h"

// Fixture of the include-cycle check: a sink.
#include "ompl_dirt/gamma/Gamma.h"

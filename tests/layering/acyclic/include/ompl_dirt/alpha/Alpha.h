// Fixture of the include-cycle check: alpha -> beta, alpha -> gamma, beta -> gamma, no cycle.
#pragma once
#include "ompl_dirt/beta/Beta.h"
#include "ompl_dirt/gamma/Gamma.h"

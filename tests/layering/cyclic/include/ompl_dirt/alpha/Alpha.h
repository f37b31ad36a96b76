// Fixture of the include-cycle check: alpha -> beta -> gamma -> alpha.
#pragma once
#include "ompl_dirt/alpha/Other.h"
#include "ompl_dirt/beta/Beta.h"

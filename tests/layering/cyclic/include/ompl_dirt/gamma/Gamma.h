// Fixture of the include-cycle check: gamma -> alpha closes the cycle.
#pragma once
#include <vector>
  #  include "ompl_dirt/alpha/Alpha.h"

// Fixture of the include-cycle check: includes of the own folder and of other libraries are no edges.
#include "ompl_dirt/beta/Beta.h"
#include "ompl_dirt/gamma/Gamma.h"
#include <ompl_dirt_other/alpha/Alpha.h>
// #include "ompl_dirt/alpha/Alpha.h" in a comment is no edge either

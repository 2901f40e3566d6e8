/* placeholder until the HCS module lands */
#include <immix/hcs.h>

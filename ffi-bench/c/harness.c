/* The exported controllers made on the heap, for a caller that sees them as opaque
 * pointers (the Rust side of the harness). */
#include <stdlib.h>

#include "system_a.h"
#include "system_b.h"

/* A System A controller at `target` with the paper's gains, or NULL. */
void *harness_system_a_new(const double target[3])
{
    system_a_t *ctl = malloc(sizeof *ctl);
    if (ctl != NULL && system_a_init(ctl, target, 3.0, 1.0, 3, 0.5) != SYSTEM_A_OK) {
        free(ctl);
        return NULL;
    }
    return ctl;
}

/* A System B controller at `target` with the paper's gains, or NULL. */
void *harness_system_b_new(const double target[3])
{
    system_b_t *ctl = malloc(sizeof *ctl);
    if (ctl != NULL && system_b_init(ctl, target, 3.0, 1.0, 3, 0.5) != SYSTEM_B_OK) {
        free(ctl);
        return NULL;
    }
    return ctl;
}

void harness_free(void *ctl)
{
    free(ctl);
}

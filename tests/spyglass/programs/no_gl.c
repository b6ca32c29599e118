/*
 * no_gl: no GL at all, and no GL library linked. A preloaded tracer must
 * leave such a process alone: same output, same exit status, no trace
 * noise on stdout.
 */
#include <stdio.h>

int main(void) {
  printf("hello %d\n", 42);
  return 0;
}

/* The round trip of a cache line between two threads pinned to CPUs 0 and 1: what the host's
   placement of those two CPUs costs a threaded pass, which moves the threads' force arrays
   between them (bench/scenes_performance.py prints it beside the thread speed-ups). Prints the
   mean round trip in ns; exits 1 where there are fewer than two CPUs to pin to. */
#define _GNU_SOURCE
#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdio.h>
#include <time.h>

enum { ROUNDS = 1000000 };
static _Atomic int turn __attribute__((aligned(64)));

static int pin(int cpu)
{
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
}

static void *answer(void *unused)
{
  (void) unused;
  if (pin(1) != 0) return NULL;
  for (int i = 0; i < ROUNDS; i++) {
    while (atomic_load_explicit(&turn, memory_order_acquire) != 1) {}
    atomic_store_explicit(&turn, 0, memory_order_release);
  }
  return NULL;
}

int main(void)
{
  cpu_set_t allowed;
  if (sched_getaffinity(0, sizeof(allowed), &allowed) != 0 || !CPU_ISSET(0, &allowed) ||
      !CPU_ISSET(1, &allowed))
    return 1;
  pthread_t other;
  if (pin(0) != 0 || pthread_create(&other, NULL, answer, NULL) != 0) return 1;
  struct timespec start, end;
  clock_gettime(CLOCK_MONOTONIC, &start);
  for (int i = 0; i < ROUNDS; i++) {
    atomic_store_explicit(&turn, 1, memory_order_release);
    while (atomic_load_explicit(&turn, memory_order_acquire) != 0) {}
  }
  clock_gettime(CLOCK_MONOTONIC, &end);
  pthread_join(other, NULL);
  printf("%.1f\n", ((end.tv_sec - start.tv_sec) * 1e9 + (end.tv_nsec - start.tv_nsec)) / ROUNDS);
  return 0;
}

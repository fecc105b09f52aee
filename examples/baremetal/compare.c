/* compare.c -- host tool of `make embedded-test`: compares the "R <output> <case> <index> <hex>"
 * lines of two runs of embedded_test.c (the host build and a target run under QEMU).
 *
 *   compare REF TEST BOUND
 * Per output: the largest relative error (largest-entry relative per case; IK q times |sin q2|,
 * as float_accuracy.c), and, if REF and TEST have the same precision, the number of entries whose
 * bits differ and the largest difference in ulp.  Fails if a relative error exceeds BOUND.
 * Both files must hold the same entries.  Exit status 0 = within bounds. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXE 4096
struct entry { char name[48]; int k, i, width; uint64_t bits; double v; };
static struct entry ref[MAXE], tst[MAXE];

static int load(const char *path, struct entry *e) {
  FILE *f = fopen(path, "r");
  char line[256], hex[32];
  int n = 0;
  if (!f) { perror(path); exit(2); }
  while (fgets(line, sizeof line, f)) {
    struct entry *x = e + n;
    if (line[0] != 'R' || n >= MAXE) continue;
    if (sscanf(line, "R %47s %d %d %31s", x->name, &x->k, &x->i, hex) != 4) continue;
    x->bits = strtoull(hex, NULL, 16);
    x->width = (int)strlen(hex) * 4;
    if (x->width == 64) { double d; memcpy(&d, &x->bits, 8); x->v = d; }
    else { uint32_t u = (uint32_t)x->bits; float s; memcpy(&s, &u, 4); x->v = s; }
    ++n;
  }
  fclose(f);
  return n;
}

/* ordered integer of an IEEE bit pattern: adjacent floats differ by 1 */
static int64_t ordered(uint64_t b, int width) {
  uint64_t sign = (uint64_t)1 << (width - 1);
  int64_t mag = (int64_t)(b & (sign - 1));
  return (b & sign) ? -mag : mag;
}

int main(int argc, char **argv) {
  int n, nt, j, bad = 0;
  double bound;
  if (argc != 4) {
    fprintf(stderr, "usage: compare REF TEST BOUND\n");
    return 2;
  }
  bound = atof(argv[3]);
  n = load(argv[1], ref);
  nt = load(argv[2], tst);
  if (n == 0 || n != nt) { printf("compare: FAILED: %d entries in %s, %d in %s\n", n, argv[1], nt, argv[2]); return 1; }
  for (j = 0; j < n; ++j)
    if (strcmp(ref[j].name, tst[j].name) || ref[j].k != tst[j].k || ref[j].i != tst[j].i ||
        (ref[j].width < tst[j].width)) {
      printf("compare: FAILED: entry %d differs in name, case, index or width\n", j);
      return 1;
    }
  /* per output name, in order of first appearance */
  for (j = 0; j < n; ++j) {
    int a, first = 1, ndiff = 0, cnt = 0, same_width = ref[j].width == tst[j].width;
    double worst = 0;
    int64_t worst_ulp = 0;
    for (a = 0; a < j; ++a) if (!strcmp(ref[a].name, ref[j].name)) { first = 0; break; }
    if (!first) continue;
    for (a = 0; a < n; ++a) {
      if (strcmp(ref[a].name, ref[j].name)) continue;
      ++cnt;
      if (same_width) {
        int64_t d = ordered(ref[a].bits, ref[a].width) - ordered(tst[a].bits, tst[a].width);
        if (d < 0) d = -d;
        if (d) ++ndiff;
        if (d > worst_ulp) worst_ulp = d;
      }
      if (ref[a].i == 0) {
        /* one case: entries a .. while same name and case */
        int b;
        double e = 0, m = 0, w = 1;
        for (b = a; b < n && !strcmp(ref[b].name, ref[a].name) && ref[b].k == ref[a].k; ++b) {
          double d = fabs(tst[b].v - ref[b].v);
          if (!(d <= e)) e = d;
          if (fabs(ref[b].v) > m) m = fabs(ref[b].v);
        }
        if (!strcmp(ref[a].name, "inverse_kinematics.q")) w = fabs(sin(ref[a + 1].v));
        e = e / m * w;
        if (!(e <= worst)) worst = e;
      }
    }
    if (same_width)
      printf("  %-22s %3d entries, %3d differ, largest difference %3lld ulp, relative %.2e%s\n", ref[j].name,
             cnt, ndiff, (long long)worst_ulp, worst, !strcmp(ref[j].name, "inverse_kinematics.q") ? " (x |sin q2|)" : "");
    else
      printf("  %-22s %3d entries, largest relative error %.2e%s\n", ref[j].name, cnt, worst,
             !strcmp(ref[j].name, "inverse_kinematics.q") ? " (times |sin q2|)" : "");
    if (!(worst <= bound)) bad = 1;
  }
  printf("compare: %s against %s: %s (bound %s, largest-entry relative)\n", argv[2], argv[1],
         bad ? "FAILED" : "ok", argv[3]);
  return bad;
}

/* lab_charts.h: the lab's SVG charts (docs/), drawn from its CSVs. */
#ifndef BS_LAB_CHARTS_H
#define BS_LAB_CHARTS_H

/* Reads acc_dir's and bench_dir's CSVs (lab accuracy, lab bench, make
 * bench-target) and writes the charts into out_dir. Returns 0, or prints a
 * message naming the file and returns 2. */
int lab_charts(const char *acc_dir, const char *bench_dir, const char *out_dir);

#endif

package io.github.cnl.tasks;

import java.util.Arrays;

/**
 * Mean, median, sample standard deviation and 95th percentile of a non-empty sample.
 *
 * @param mean the arithmetic mean
 * @param median the middle value, or the mean of the two middle values
 * @param std the sample standard deviation (divisor n − 1), 0 for a single value
 * @param p95 the 95th percentile: the sorted values interpolated linearly at rank 0.95 (n − 1),
 *     counted from 0, and never below the median
 */
public record SampleSummary(double mean, double median, double std, double p95) {

    /**
     * {@return its summary}
     *
     * @param values the sample, at least one value (not modified)
     * @throws IllegalArgumentException if {@code values} is empty
     */
    public static SampleSummary of(double[] values) {
        int n = values.length;
        if (n == 0) {
            throw new IllegalArgumentException("values must hold >= 1 value, got 0");
        }
        double sum = 0;
        for (double v : values) {
            sum += v;
        }
        double mean = sum / n;
        double squares = 0;
        for (double v : values) {
            squares += (v - mean) * (v - mean);
        }
        double std = n == 1 ? 0 : Math.sqrt(squares / (n - 1));
        double[] sorted = values.clone();
        Arrays.sort(sorted);
        double median = n % 2 == 1 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
        return new SampleSummary(mean, median, std, Math.max(median, percentile95(sorted)));
    }

    /**
     * {@return the sorted values interpolated linearly at rank 0.95 (n − 1), counted from 0}
     *
     * @param sorted at least one value, in ascending order
     */
    static double percentile95(double[] sorted) {
        int n = sorted.length;
        double h = 0.95 * (n - 1);
        int lo = (int) Math.floor(h);
        return lo + 1 < n ? sorted[lo] + (h - lo) * (sorted[lo + 1] - sorted[lo]) : sorted[lo];
    }
}

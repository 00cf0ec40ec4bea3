package io.github.cnl.experiment;

import java.util.Arrays;

/**
 * The mean and sample standard deviation of some values.
 *
 * @param mean the arithmetic mean
 * @param std the sample standard deviation (n - 1 in the denominator), 0 for one value
 */
public record MeanStd(double mean, double std) {

    /**
     * Computes both in two passes.
     *
     * @param values at least one value
     * @return their mean and standard deviation
     * @throws IllegalArgumentException if there is no value
     */
    public static MeanStd of(double[] values) {
        return compute(values);
    }

    /**
     * The mean and deviation of the values measured, the NaN of an optional metric left unmeasured
     * aside: {@link #of} when every value is a number, both NaN when none is.
     *
     * @param values at least one value
     * @return their mean and standard deviation
     * @throws IllegalArgumentException if there is no value
     */
    public static MeanStd ofMeasured(double[] values) {
        if (values.length == 0) {
            throw new IllegalArgumentException("values must hold at least one value, got 0");
        }
        double[] measured = Arrays.stream(values).filter(v -> !Double.isNaN(v)).toArray();
        if (measured.length == 0) {
            return new MeanStd(Double.NaN, Double.NaN);
        }
        return compute(measured);
    }

    private static MeanStd compute(double[] values) {
        if (values.length == 0) {
            throw new IllegalArgumentException("values must hold at least one value, got 0");
        }
        double sum = 0;
        for (double v : values) {
            sum += v;
        }
        double mean = sum / values.length;
        if (values.length == 1) {
            return new MeanStd(mean, 0);
        }
        double squares = 0;
        for (double v : values) {
            squares += (v - mean) * (v - mean);
        }
        return new MeanStd(mean, Math.sqrt(squares / (values.length - 1)));
    }
}

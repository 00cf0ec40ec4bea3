package io.github.cnl.experiment;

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

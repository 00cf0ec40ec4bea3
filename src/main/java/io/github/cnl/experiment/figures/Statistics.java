package io.github.cnl.experiment.figures;

/** Mean and sample standard deviation of a few numbers. */
final class Statistics {

    private Statistics() {
    }

    /**
     * @param values at least one number
     * @return their arithmetic mean
     */
    static double mean(double[] values) {
        if (values.length == 0) {
            throw new IllegalArgumentException("values must hold at least one number, got none");
        }
        double sum = 0;
        for (double v : values) {
            sum += v;
        }
        return sum / values.length;
    }

    /**
     * @param values at least one number
     * @return the sample standard deviation (divisor n - 1), 0 for a single number
     */
    static double sampleStd(double[] values) {
        double mean = mean(values);
        if (values.length == 1) {
            return 0;
        }
        double squares = 0;
        for (double v : values) {
            squares += (v - mean) * (v - mean);
        }
        return Math.sqrt(squares / (values.length - 1));
    }
}

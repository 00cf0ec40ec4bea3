package io.github.cnl.figures;

import java.util.List;

/**
 * The mean and sample standard deviation of a point's values (the episodes' mean errors).
 *
 * @param mean the mean
 * @param std the sample standard deviation, 0 for a single value
 * @param count how many values, at least 1
 */
record Spread(double mean, double std, int count) {

    /**
     * @param values at least one value
     * @return their spread
     * @throws IllegalArgumentException if there is no value
     */
    static Spread of(List<Double> values) {
        if (values.isEmpty()) {
            throw new IllegalArgumentException("values must hold >= 1 value, got 0");
        }
        double sum = 0;
        for (double v : values) {
            sum += v;
        }
        double mean = sum / values.size();
        if (values.size() < 2) {
            return new Spread(mean, 0, 1);
        }
        double squares = 0;
        for (double v : values) {
            squares += (v - mean) * (v - mean);
        }
        return new Spread(mean, Math.sqrt(squares / (values.size() - 1)), values.size());
    }
}

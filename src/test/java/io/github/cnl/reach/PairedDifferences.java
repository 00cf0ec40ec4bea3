package io.github.cnl.reach;

/** A running mean and standard error of paired differences, for the claims tests. */
final class PairedDifferences {

    private double sum;
    private double squares;
    private int count;

    void add(double v) {
        sum += v;
        squares += v * v;
        count++;
    }

    double mean() {
        return sum / count;
    }

    double standardError() {
        double m = mean();
        return Math.sqrt((squares / count - m * m) * count / (count - 1) / count);
    }

    @Override
    public String toString() {
        return String.format(java.util.Locale.ROOT, "mean difference %.5f, standard error %.5f, %d pairs", mean(),
                standardError(), count);
    }
}

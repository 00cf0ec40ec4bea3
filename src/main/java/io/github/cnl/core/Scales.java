package io.github.cnl.core;

/**
 * The scales a learner derives from what it has seen (ALGORITHM.md §3): the minimum and maximum of
 * each perception and of the oracle over exogenous situations, and from their spans the creation
 * radius, the maximum range length, the approximation error distance and the neighbourhood radii.
 * A zero span counts as 1. It also tracks the reference spans of the last full uselessness pass.
 */
final class Scales {

    private final int n;
    private final double precision;
    private final double multiplier;
    private final double[] min;
    private final double[] max;
    private double oracleMin;
    private double oracleMax;
    private boolean seen;
    private final double[] span;
    private final double[] reference;
    private final double[] creationRadius;
    private final double[] maxLength;
    private final double[] aed;
    private final double[] neighborhoodRadius;

    Scales(LearnerConfig config) {
        n = config.perceptions();
        precision = config.precisionRange();
        multiplier = config.neighborhoodMultiplier();
        min = new double[n];
        max = new double[n];
        span = new double[n];
        reference = new double[n];
        creationRadius = new double[n];
        maxLength = new double[n];
        aed = new double[n];
        neighborhoodRadius = new double[n];
        java.util.Arrays.fill(span, 1);
        java.util.Arrays.fill(reference, 1);
        derive();
    }

    /**
     * Takes in an exogenous situation.
     *
     * @return whether a full uselessness pass is due: some span reached twice its reference
     */
    boolean observe(double[] p, double oracle) {
        if (!seen) {
            seen = true;
            System.arraycopy(p, 0, min, 0, n);
            System.arraycopy(p, 0, max, 0, n);
            oracleMin = oracle;
            oracleMax = oracle;
            derive();
            System.arraycopy(span, 0, reference, 0, n);
            return false;
        }
        boolean changed = false;
        for (int i = 0; i < n; i++) {
            if (p[i] < min[i]) {
                min[i] = p[i];
                changed = true;
            } else if (p[i] > max[i]) {
                max[i] = p[i];
                changed = true;
            }
        }
        oracleMin = Math.min(oracleMin, oracle);
        oracleMax = Math.max(oracleMax, oracle);
        if (!changed) {
            return false;
        }
        derive();
        for (int i = 0; i < n; i++) {
            if (span[i] >= 2 * reference[i]) {
                System.arraycopy(span, 0, reference, 0, n);
                return true;
            }
        }
        return false;
    }

    private void derive() {
        for (int i = 0; i < n; i++) {
            double s = seen ? max[i] - min[i] : 0;
            span[i] = s > 0 ? s : 1;
            creationRadius[i] = span[i] * precision;
            maxLength[i] = 2 * creationRadius[i];
            aed[i] = 0.25 * creationRadius[i];
            neighborhoodRadius[i] = multiplier * creationRadius[i];
        }
    }

    boolean seen() {
        return seen;
    }

    double[] span() {
        return span;
    }

    double[] creationRadius() {
        return creationRadius;
    }

    double[] maxLength() {
        return maxLength;
    }

    double[] aed() {
        return aed;
    }

    double[] neighborhoodRadius() {
        return neighborhoodRadius;
    }

    /** @return {@code k_N * span_O * rho}, the prediction neighbourhood radius (a zero span counts as 1) */
    double predictionNeighborhoodRadius() {
        double s = seen ? oracleMax - oracleMin : 0;
        return multiplier * (s > 0 ? s : 1) * precision;
    }

    double[] min() {
        return min.clone();
    }

    double[] max() {
        return max.clone();
    }

    double oracleMin() {
        return oracleMin;
    }

    double oracleMax() {
        return oracleMax;
    }

    double[] reference() {
        return reference.clone();
    }

    void restore(double[] mins, double[] maxs, double oMin, double oMax, double[] ref, boolean wasSeen) {
        System.arraycopy(mins, 0, min, 0, n);
        System.arraycopy(maxs, 0, max, 0, n);
        oracleMin = oMin;
        oracleMax = oMax;
        seen = wasSeen;
        derive();
        System.arraycopy(ref, 0, reference, 0, n);
    }
}

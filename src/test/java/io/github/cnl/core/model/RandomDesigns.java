package io.github.cnl.core.model;

import io.github.cnl.core.SeededRandom;
import org.apache.commons.math3.stat.regression.MillerUpdatingRegression;

/** Random regression designs for the tests of {@link WeightedMillerRegression}, and the reference fit. */
final class RandomDesigns {

    /** The ways a design is made rank deficient. */
    enum Deficiency {
        /** A column repeats another. */
        DUPLICATE,
        /** A column is constant, hence a multiple of the intercept. */
        CONSTANT,
        /** A column is a combination of two others. */
        COMBINATION,
        /** A column is zero throughout. */
        ZERO,
        /** Fewer distinct rows than coefficients, each repeated. */
        FEW_DISTINCT_ROWS
    }

    /** A design: rows of regressors and their regressands. */
    record Design(double[][] x, double[] y) {
        int dimension() {
            return x[0].length;
        }
    }

    private RandomDesigns() {
    }

    /**
     * A full-rank design with columns of scales 10^-3 to 10^3 and offsets up to ten scales, a
     * quarter of the designs having values rounded to integers (so that exact zeros occur), and a
     * noisy affine regressand.
     */
    static Design random(int n, int rows, long seed) {
        return random(n, rows, seed, true);
    }

    /** A design as {@link #random(int, int, long)}, its columns centred on zero unless {@code offsets}. */
    static Design random(int n, int rows, long seed, boolean offsets) {
        SeededRandom random = new SeededRandom(seed);
        double[] scale = new double[n];
        double[] offset = new double[n];
        double[] slope = new double[n + 1];
        boolean integers = random.nextInt(4) == 0;
        slope[0] = random.nextGaussian() * Math.pow(10, random.nextDouble(-2, 2));
        for (int j = 0; j < n; j++) {
            scale[j] = integers ? 1 + random.nextInt(3) : Math.pow(10, random.nextDouble(-3, 3));
            offset[j] = !offsets ? 0 : integers ? random.nextInt(-2, 3) : random.nextDouble(-10, 10) * scale[j];
            slope[j + 1] = random.nextGaussian() / scale[j];
        }
        double noise = Math.pow(10, random.nextDouble(-6, 0));
        double[][] x = new double[rows][n];
        double[] y = new double[rows];
        for (int k = 0; k < rows; k++) {
            double v = slope[0];
            for (int j = 0; j < n; j++) {
                double e = offset[j] + scale[j] * random.nextGaussian();
                x[k][j] = integers ? Math.rint(e) : e;
                v += slope[j + 1] * x[k][j];
            }
            y[k] = v + noise * random.nextGaussian();
        }
        return new Design(x, y);
    }

    /** A design of {@link #random} made rank deficient in the given way (needs n &ge; 2 for some). */
    static Design deficient(int n, int rows, long seed, Deficiency kind) {
        Design base = random(n, rows, seed);
        SeededRandom random = new SeededRandom(~seed);
        double[][] x = base.x();
        int target = random.nextInt(n);
        int other = (target + 1 + random.nextInt(Math.max(1, n - 1))) % n;
        int third = (target + 1 + random.nextInt(Math.max(1, n - 1))) % n;
        double a = random.nextGaussian();
        double b = random.nextGaussian();
        double constant = random.nextGaussian() * 10;
        for (int k = 0; k < rows; k++) {
            switch (kind) {
                case DUPLICATE -> x[k][target] = x[k][other];
                case CONSTANT -> x[k][target] = constant;
                case COMBINATION -> x[k][target] = a * x[k][other] + b * x[k][third];
                case ZERO -> x[k][target] = 0.0;
                case FEW_DISTINCT_ROWS -> x[k] = x[k % Math.max(1, n - 1)].clone();
            }
        }
        double[] y = base.y();
        if (kind == Deficiency.FEW_DISTINCT_ROWS) {
            for (int k = 0; k < rows; k++) {
                y[k] = y[k % Math.max(1, n - 1)];
            }
        }
        return new Design(x, y);
    }

    /** Commons Math's estimates on the design, the reference of the bit-identity tests. */
    static double[] commonsMath(Design design) {
        MillerUpdatingRegression regression = new MillerUpdatingRegression(design.dimension(), true);
        regression.addObservations(design.x(), design.y());
        return regression.regress().getParameterEstimates();
    }

    /** The lean engine's raw estimates on the design, rows of unit weight. */
    static double[] lean(Design design) {
        WeightedMillerRegression regression = new WeightedMillerRegression(design.dimension());
        for (int k = 0; k < design.x().length; k++) {
            regression.addRow(design.x()[k], 0, design.y()[k]);
        }
        double[] a = new double[design.dimension() + 1];
        regression.estimates(a);
        return a;
    }
}

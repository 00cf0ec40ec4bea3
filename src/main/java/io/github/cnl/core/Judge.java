package io.github.cnl.core;

import io.github.cnl.core.model.LocalModel;

/**
 * How a context's prediction is measured against a learning situation {@code (P, O)}
 * (docs/SPECIFICATION.md §5, step 2, and §8): the error of each output, absolute or orthogonal as the
 * configuration says; the prediction is good when every output's error is at most its own margin;
 * predictions are compared by the largest ratio {@code error_k / margin_k}, or with one output by
 * the error itself, which orders the same way without the rounding of a division.
 */
final class Judge {

    private final int m;
    private final double[] margins;
    private final boolean orthogonal;

    Judge(LearnerConfig config) {
        this.m = config.outputs();
        this.margins = config.errorMarginsView();
        this.orthogonal = config.predictionError() == PredictionError.ORTHOGONAL;
    }

    /** The error of output {@code k}'s prediction at {@code (p, oracle)}. */
    private double outputError(LocalModel model, double[] p, double[] oracle, int k) {
        double e = Math.abs(model.predict(k, p) - oracle[k]);
        return orthogonal ? e / model.slopeNorm(k) : e;
    }

    /**
     * @return the error by which predictions are compared: with one output the output's error, with
     *     several the largest ratio {@code error_k / margin_k}
     */
    double error(LocalModel model, double[] p, double[] oracle) {
        if (m == 1) {
            return outputError(model, p, oracle, 0);
        }
        double worst = 0;
        for (int k = 0; k < m; k++) {
            worst = Math.max(worst, outputError(model, p, oracle, k) / margins[k]);
        }
        return worst;
    }

    /**
     * @param error {@link #error} of the same arguments
     * @return whether every output is within its own margin
     */
    boolean isGood(LocalModel model, double[] p, double[] oracle, double error) {
        return m == 1 ? error <= margins[0] : isGood(model, p, oracle);
    }

    /** @return whether every output's error is at most its own margin */
    boolean isGood(LocalModel model, double[] p, double[] oracle) {
        for (int k = 0; k < m; k++) {
            if (!(outputError(model, p, oracle, k) <= margins[k])) {
                return false;
            }
        }
        return true;
    }
}

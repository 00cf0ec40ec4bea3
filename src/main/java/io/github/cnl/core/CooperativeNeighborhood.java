package io.github.cnl.core;

import java.util.List;
import java.util.random.RandomGenerator;

/**
 * Cooperative neighbourhood learning (docs/SPECIFICATION.md §5, step 6; the paper's §3.3): the best context
 * asks each of its neighbours for an endogenous learning situation, drawn uniformly in the
 * intersection of the neighbourhood box and the neighbour's box and labelled by the neighbour's
 * model; those within the prediction neighbourhood radius of the best context's last prediction
 * are kept and learnt together at the endogenous weight. With several outputs a situation is
 * labelled on every output by the neighbour's model, and kept only when every output is within its
 * own radius {@code k_N * span_O,k * rho} of the best context's last prediction of that output. Neighbours destroyed as useless at step 3
 * of the same cycle take no part (the paper does not say; a destroyed context has no say), and a
 * neighbour whose box, moved by its judgement, no longer meets the neighbourhood box proposes nothing.
 */
final class CooperativeNeighborhood {

    private final ContextLearner learner;
    private double[][] xs = new double[8][];
    private double[][] ys = new double[8][];

    CooperativeNeighborhood(ContextLearner learner) {
        this.learner = learner;
    }

    /**
     * @param best the best context of the cycle
     * @param neighbors the neighbourhood found at step 1, in id order
     * @param p the situation's perceptions
     * @param lastPrediction the best context's prediction of each output at {@code p} (not modified)
     */
    void cooperate(ContextAgent best, List<ContextAgent> neighbors, double[] p, double[] lastPrediction) {
        int n = p.length;
        int m = lastPrediction.length;
        double[] radius = learner.scales().neighborhoodRadius();
        double[] predictionRadius = learner.scales().predictionNeighborhoodRadius();
        RandomGenerator random = learner.environment().random();
        int proposed = 0;
        int kept = 0;
        for (ContextAgent c : neighbors) {
            if (c == best || c.isDestroyed()) {
                continue;
            }
            if (kept == xs.length) {
                grow();
            }
            if (xs[kept] == null) {
                xs[kept] = new double[n];
                ys[kept] = new double[m];
            }
            double[] x = xs[kept];
            ValidityBox box = c.box();
            boolean empty = false;
            for (int i = 0; i < n; i++) {
                double lo = Math.max(p[i] - radius[i], box.start(i));
                double hi = Math.min(p[i] + radius[i], box.end(i));
                if (lo > hi) {
                    empty = true;
                    break;
                }
                x[i] = lo + (hi - lo) * random.nextDouble();
            }
            if (empty) {
                continue;
            }
            proposed++;
            double[] y = ys[kept];
            c.model().predictAll(x, y);
            boolean near = true;
            for (int k = 0; k < m && near; k++) {
                near = Math.abs(y[k] - lastPrediction[k]) < predictionRadius[k];
            }
            if (near) {
                kept++;
            }
        }
        if (kept > 0) {
            learner.learnEndogenous(best, xs, ys, kept);
        }
        learner.cooperated(best, proposed, kept);
    }

    private void grow() {
        double[][] x = new double[xs.length * 2][];
        System.arraycopy(xs, 0, x, 0, xs.length);
        xs = x;
        double[][] y = new double[ys.length * 2][];
        System.arraycopy(ys, 0, y, 0, ys.length);
        ys = y;
    }
}

package io.github.cnl.core;

import io.github.cnl.core.model.LocalModel;
import java.util.ArrayList;
import java.util.List;

/**
 * The unproductive-situation rule (docs/SPECIFICATION.md §5, step 5), when no good valid context remains:
 * extend the closest context whose model is good at {@code P} and which can include {@code P}
 * without any range exceeding its maximum length; else create a new context centred on {@code P},
 * sized and initialised from the surviving neighbours. With several outputs, "good at {@code P}"
 * means good on every output, each within its own error margin.
 */
final class UnproductiveSituation {

    private final ContextLearner learner;
    private final List<ContextAgent> nearby = new ArrayList<>();
    private final double[] lo;
    private final double[] hi;

    UnproductiveSituation(ContextLearner learner, int n) {
        this.learner = learner;
        this.lo = new double[n];
        this.hi = new double[n];
    }

    /**
     * Extends a context towards {@code P} if one qualifies.
     *
     * @return the extended context, now the best, or null if none qualifies
     */
    ContextAgent extend(double[] p, double[] oracle) {
        Scales scales = learner.scales();
        double[] reach = scales.creationRadius();
        for (int i = 0; i < p.length; i++) {
            lo[i] = p[i] - 2 * reach[i];
            hi[i] = p[i] + 2 * reach[i];
        }
        nearby.clear();
        learner.index().queryInAnyOrder(lo, hi, nearby);
        double[] maxLength = scales.maxLength();
        ContextAgent chosen = Closest.among(nearby, null, p, scales.span(),
                c -> c.judgement() != Judgement.BAD
                        && learner.judge().isGood(c.model(), p, oracle)
                        && c.box().canInclude(p, maxLength));
        if (chosen != null) {
            chosen.box().include(p);
            learner.index().moved(chosen);
            chosen.incrementConfidence();
            learner.learnExogenous(chosen);
            learner.extended(chosen);
        }
        return chosen;
    }

    /**
     * Creates a context centred on {@code P}: half-widths the mean of the surviving neighbours'
     * half-widths noted at perception (the creation radius if none survives), model a copy of the
     * closest surviving neighbour's whose model is good at {@code P} on every output (else the
     * constant {@code O}, output by output), then updated with the situation.
     *
     * @param neighbors the neighbourhood found at step 1, in id order
     * @return the new context, added to the learner at the end of the cycle
     */
    ContextAgent create(double[] p, double[] oracle, List<ContextAgent> neighbors) {
        int n = p.length;
        double[] half = new double[n];
        int survivors = 0;
        for (ContextAgent c : neighbors) {
            if (!c.isDestroyed()) {
                for (int i = 0; i < n; i++) {
                    half[i] += c.halfWidthAtPerception(i);
                }
                survivors++;
            }
        }
        double[] radius = learner.scales().creationRadius();
        for (int i = 0; i < n; i++) {
            half[i] = survivors == 0 ? radius[i] : half[i] / survivors;
        }
        ContextAgent source = Closest.among(neighbors, null, p, learner.scales().span(),
                c -> learner.judge().isGood(c.model(), p, oracle));
        LocalModel model = source != null ? source.model().copy() : LocalModel.constant(n, oracle);
        ContextAgent created = new ContextAgent(learner, ValidityBox.centred(p, half), model);
        learner.addContext(created);
        learner.learnExogenous(created);
        learner.created(created);
        return created;
    }
}

package io.github.cnl.core;

import java.util.function.Predicate;

/**
 * Chooses "the closest" context to a point (docs/SPECIFICATION.md §4): smallest Euclidean distance to the
 * box over the perceptions concerned, each coordinate divided by its span; ties broken by the
 * distance to the centre, then by creation order.
 */
final class Closest {

    private Closest() {
    }

    /**
     * @param candidates contexts in any order (ties go to the lowest id)
     * @param indices the perceptions concerned, or null for all
     * @param values the point's values on those perceptions
     * @param span the spans
     * @param accept which candidates may be chosen
     * @return the closest accepted candidate, or null if none is accepted
     */
    static ContextAgent among(Iterable<ContextAgent> candidates, int[] indices, double[] values, double[] span,
            Predicate<ContextAgent> accept) {
        ContextAgent best = null;
        double bestBox = 0;
        double bestCentre = 0;
        for (ContextAgent c : candidates) {
            if (c.isDestroyed() || !accept.test(c)) {
                continue;
            }
            double box = c.box().boxDistance2(indices, values, span);
            if (best != null && box > bestBox) {
                continue;
            }
            double centre = c.box().centreDistance2(indices, values, span);
            if (best == null || box < bestBox || centre < bestCentre
                    || (centre == bestCentre && c.id() < best.id())) {
                best = c;
                bestBox = box;
                bestCentre = centre;
            }
        }
        return best;
    }
}

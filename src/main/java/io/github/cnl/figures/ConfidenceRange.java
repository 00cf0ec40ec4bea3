package io.github.cnl.figures;

import io.github.cnl.core.ContextSnapshot;
import io.github.cnl.core.LearnerSnapshot;
import java.util.Collection;

/**
 * The confidences a colour scale spans: the panels of one figure drawn with one range compare by
 * colour (the paper's Fig. 4 without and with cooperation, say).
 *
 * @param lowest the lowest confidence shown
 * @param highest the highest confidence shown, at least {@code lowest}
 */
public record ConfidenceRange(int lowest, int highest) {

    /**
     * Checks the bounds.
     *
     * @param lowest the lowest confidence shown
     * @param highest the highest confidence shown
     * @throws IllegalArgumentException if {@code highest < lowest}
     */
    public ConfidenceRange {
        if (highest < lowest) {
            throw new IllegalArgumentException("confidence range must have lowest <= highest, got [" + lowest + ", "
                    + highest + "]");
        }
    }

    /**
     * The range of the contexts of some snapshots.
     *
     * @param snapshots learners' snapshots, at least one context in all
     * @return the lowest and the highest confidence of their contexts
     * @throws IllegalArgumentException if they hold no context
     */
    public static ConfidenceRange of(Collection<LearnerSnapshot> snapshots) {
        int lo = Integer.MAX_VALUE;
        int hi = Integer.MIN_VALUE;
        for (LearnerSnapshot s : snapshots) {
            for (ContextSnapshot c : s.contexts()) {
                lo = Math.min(lo, c.confidence());
                hi = Math.max(hi, c.confidence());
            }
        }
        if (lo > hi) {
            throw new IllegalArgumentException("snapshots must hold at least one context, got none");
        }
        return new ConfidenceRange(lo, hi);
    }

    /**
     * This range widened to hold a confidence.
     *
     * @param confidence a confidence
     * @return the smallest range holding this one and {@code confidence}
     */
    ConfidenceRange with(int confidence) {
        return new ConfidenceRange(Math.min(lowest, confidence), Math.max(highest, confidence));
    }
}

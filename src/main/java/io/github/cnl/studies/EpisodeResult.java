package io.github.cnl.studies;

import java.util.Objects;

/**
 * What one learning episode measured (docs/SPECIFICATION.md §11): the goal error E<sub>T</sub> over the
 * goals, as a fraction of the reachable diameter, the learner's state and counters at the end of
 * the training, and the wall time of each phase.
 *
 * @param parameters the parameters of the episode
 * @param meanError the mean of E<sub>T</sub> over the goals
 * @param medianError the median of E<sub>T</sub> over the goals
 * @param stdError the sample standard deviation of E<sub>T</sub> over the goals (0 for one goal)
 * @param p95Error the 95th percentile of E<sub>T</sub> over the goals
 * @param contexts contexts alive at the end
 * @param endogenousKept endogenous learning situations kept
 * @param endogenousProposed endogenous learning situations proposed
 * @param meanNeighborhoodSize mean over the learning cycles of the neighbourhood size, the best
 *     context excluded
 * @param contextsCreated contexts created
 * @param contextsDestroyed contexts destroyed as useless
 * @param extensions extensions towards an unproductive situation
 * @param goodPredictions good judgements (extensions not counted)
 * @param badPredictions bad judgements
 * @param failedFits model updates whose fit failed
 * @param learningSeconds wall time of the training phase, in seconds
 * @param exploitationSeconds wall time of the exploitation phase, in seconds
 */
public record EpisodeResult(
        EpisodeParameters parameters,
        double meanError,
        double medianError,
        double stdError,
        double p95Error,
        int contexts,
        long endogenousKept,
        long endogenousProposed,
        double meanNeighborhoodSize,
        long contextsCreated,
        long contextsDestroyed,
        long extensions,
        long goodPredictions,
        long badPredictions,
        long failedFits,
        double learningSeconds,
        double exploitationSeconds) {

    /**
     * Requires the parameters.
     *
     * @param parameters the parameters of the episode
     * @param meanError the mean of E<sub>T</sub> over the goals
     * @param medianError the median of E<sub>T</sub> over the goals
     * @param stdError the sample standard deviation of E<sub>T</sub> over the goals (0 for one goal)
     * @param p95Error the 95th percentile of E<sub>T</sub> over the goals
     * @param contexts contexts alive at the end
     * @param endogenousKept endogenous learning situations kept
     * @param endogenousProposed endogenous learning situations proposed
     * @param meanNeighborhoodSize mean over the learning cycles of the neighbourhood size, the best
     *     context excluded
     * @param contextsCreated contexts created
     * @param contextsDestroyed contexts destroyed as useless
     * @param extensions extensions towards an unproductive situation
     * @param goodPredictions good judgements (extensions not counted)
     * @param badPredictions bad judgements
     * @param failedFits model updates whose fit failed
     * @param learningSeconds wall time of the training phase, in seconds
     * @param exploitationSeconds wall time of the exploitation phase, in seconds
     */
    public EpisodeResult {
        Objects.requireNonNull(parameters, "parameters");
    }

    /**
     * {@return this result with both wall times set to 0, so that results of the same seed compare
     *     equal}
     */
    public EpisodeResult withoutTimes() {
        return new EpisodeResult(parameters, meanError, medianError, stdError, p95Error, contexts, endogenousKept,
                endogenousProposed, meanNeighborhoodSize, contextsCreated, contextsDestroyed, extensions,
                goodPredictions, badPredictions, failedFits, 0, 0);
    }
}

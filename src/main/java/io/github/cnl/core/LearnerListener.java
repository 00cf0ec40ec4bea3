package io.github.cnl.core;

/**
 * Observes what happens in a learner's cycles, for users who visualise or log the system (AMAK
 * style). Every method has an empty default; a learner with no listener does no work for them.
 * Listeners are called synchronously, inside the cycle: they must not call the learner's mutating
 * methods. Calling {@link ContextLearner#snapshot()} from {@link #onCycleEnd} is safe.
 */
public interface LearnerListener {

    /**
     * A context was created for an unproductive situation.
     *
     * @param context the new context
     */
    default void onContextCreated(ContextSnapshot context) {
    }

    /**
     * A context was destroyed as useless: one of its ranges is shorter than the approximation error
     * distance.
     *
     * @param contextId the destroyed context's id
     */
    default void onContextDestroyed(long contextId) {
    }

    /**
     * A valid context was judged.
     *
     * @param contextId the context's id
     * @param good whether its error was within the error margin (every output within its own)
     * @param error its error at the situation; with several outputs the largest ratio
     *     {@code error_k / margin_k}
     */
    default void onJudged(long contextId, boolean good, double error) {
    }

    /**
     * A context judged bad moved one border to exclude the situation.
     *
     * @param contextId the context's id
     * @param perception the perception whose range shrank
     */
    default void onContextShrunk(long contextId, int perception) {
    }

    /**
     * A context was extended to include an unproductive situation.
     *
     * @param contextId the context's id
     */
    default void onContextExtended(long contextId) {
    }

    /**
     * The best context asked its neighbours for endogenous situations.
     *
     * @param bestId the best context's id
     * @param proposed situations drawn
     * @param kept situations kept by the filter and learnt
     */
    default void onEndogenousSituations(long bestId, int proposed, int kept) {
    }

    /**
     * A learning cycle ended; creations and destructions are applied.
     *
     * @param cycle the number of learning cycles so far
     */
    default void onCycleEnd(long cycle) {
    }
}

package io.github.cnl.core;

/**
 * Observes what happens in a learner's cycles, for users who visualise or log the system (AMAK
 * style). Every method has an empty default; a learner with no listener does no work for them.
 *
 * <p>The learner collects the events of a cycle and delivers them, in the order they happened, once
 * the cycle has committed (every rule applied, creations and destructions in effect, counters up to
 * date), then {@link #onCycleEnd}; all of it synchronously, in the thread that called
 * {@link ContextLearner#learn}, before that call returns. So the learner a listener sees is the one
 * after the whole cycle, whichever event it hears (a created context's snapshot is as it was
 * created). A listener that throws cannot leave a half-done cycle: the other listeners and events
 * are still delivered, and the first exception then propagates out of {@code learn} (later ones
 * suppressed in it), the learner complete and consistent. A listener may read the learner
 * ({@link ContextLearner#snapshot()}, {@link ContextLearner#statistics()}, predictions and
 * exploitations); a {@code learn} from a listener is refused with an {@link IllegalStateException}.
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

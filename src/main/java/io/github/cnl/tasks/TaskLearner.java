package io.github.cnl.tasks;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.Exploitation;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.core.SeededRandom;
import java.util.List;
import java.util.Objects;

/**
 * The learner of a task: n perceptions to m &ge; 1 outputs, fed and asked with the task's vectors.
 * It is the one place where a task's outputs meet the context learner, which today learns one
 * output: this class holds one {@link ContextLearner} per output, all given the same perceptions
 * in the same order. Output 0's learner has the configuration's seed, output k &gt; 0's the seed
 * {@code SeededRandom.derive(seed, k)}; with one output it is exactly the configured learner.
 *
 * <p>An answer to a {@link Query} is output 0's exploitation (its completed perceptions and
 * prediction); every further output is predicted by its own learner at those completed
 * perceptions. Not thread-safe, like the learners it holds.
 */
public final class TaskLearner {

    private final ContextLearner[] learners;

    /**
     * @param config the configuration of the learners (of output 0; the others differ by their seed)
     * @param outputs the number m of outputs, at least 1
     * @throws IllegalArgumentException if {@code outputs < 1}
     */
    public TaskLearner(LearnerConfig config, int outputs) {
        Objects.requireNonNull(config, "config");
        if (outputs < 1) {
            throw new IllegalArgumentException("outputs must be >= 1, got " + outputs);
        }
        learners = new ContextLearner[outputs];
        for (int k = 0; k < outputs; k++) {
            LearnerConfig c = k == 0 ? config : config.toBuilder().seed(SeededRandom.derive(config.seed(), k)).build();
            learners[k] = new ContextLearner(c);
        }
    }

    /** @return the number n of perceptions */
    public int perceptions() {
        return learners[0].perceptions();
    }

    /** @return the number m of outputs */
    public int outputs() {
        return learners.length;
    }

    /**
     * Learns one exogenous learning situation: one learning cycle of every output's learner.
     *
     * @param perceptions n finite values (not modified)
     * @param outputs the m finite values of the outputs (not modified)
     * @throws IllegalArgumentException if a vector is malformed; no learner has learnt anything then
     */
    public void learn(double[] perceptions, double[] outputs) {
        checkOutputs(outputs);
        checkPerceptions(perceptions);
        for (int k = 0; k < learners.length; k++) {
            learners[k].learn(perceptions, outputs[k]);
        }
    }

    /**
     * @param query the perceptions given
     * @return the completed perceptions and the m predicted outputs
     * @throws IllegalArgumentException if an index of the query is not a perception
     * @throws IllegalStateException if nothing was learnt yet
     */
    public Answer answer(Query query) {
        Objects.requireNonNull(query, "query");
        Exploitation first = learners[0].exploit(query.givenIndices(), query.givenValues());
        double[] completed = first.perceptions();
        double[] outputs = new double[learners.length];
        outputs[0] = first.prediction();
        for (int k = 1; k < learners.length; k++) {
            outputs[k] = learners[k].predict(completed);
        }
        return new Answer(completed, outputs);
    }

    /**
     * @param perceptions n finite values (not modified)
     * @return the m predicted outputs
     * @throws IllegalArgumentException if the vector is malformed
     * @throws IllegalStateException if nothing was learnt yet
     */
    public double[] predict(double[] perceptions) {
        checkPerceptions(perceptions);
        double[] outputs = new double[learners.length];
        for (int k = 0; k < learners.length; k++) {
            outputs[k] = learners[k].predict(perceptions);
        }
        return outputs;
    }

    /**
     * The counters of the learning: with one output, the learner's; with several, every counter
     * added over the outputs' learners (as if one learner had run all their cycles, so that the
     * mean neighbourhood size stays a mean per cycle).
     *
     * @return the counters
     */
    public LearnerStatistics statistics() {
        if (learners.length == 1) {
            return learners[0].statistics();
        }
        long cycles = 0;
        int alive = 0;
        long created = 0;
        long destroyed = 0;
        long extensions = 0;
        long good = 0;
        long bad = 0;
        long proposed = 0;
        long kept = 0;
        long neighbours = 0;
        long failed = 0;
        for (ContextLearner l : learners) {
            LearnerStatistics s = l.statistics();
            cycles += s.learningCycles();
            alive += s.contextsAlive();
            created += s.contextsCreated();
            destroyed += s.contextsDestroyed();
            extensions += s.extensions();
            good += s.goodPredictions();
            bad += s.badPredictions();
            proposed += s.endogenousProposed();
            kept += s.endogenousKept();
            neighbours += s.neighborhoodSizeSum();
            failed += s.failedFits();
        }
        return new LearnerStatistics(cycles, alive, created, destroyed, extensions, good, bad, proposed, kept,
                neighbours, failed);
    }

    /** @return the context learners, output 0's first (the live objects) */
    public List<ContextLearner> learners() {
        return List.of(learners);
    }

    private void checkOutputs(double[] outputs) {
        Objects.requireNonNull(outputs, "outputs");
        if (outputs.length != learners.length) {
            throw new IllegalArgumentException("expected " + learners.length + " outputs, got " + outputs.length);
        }
        for (int k = 0; k < outputs.length; k++) {
            if (!Double.isFinite(outputs[k])) {
                throw new IllegalArgumentException("output " + k + " must be finite, got " + outputs[k]);
            }
        }
    }

    private void checkPerceptions(double[] perceptions) {
        Objects.requireNonNull(perceptions, "perceptions");
        int n = perceptions();
        if (perceptions.length != n) {
            throw new IllegalArgumentException("expected " + n + " perceptions, got " + perceptions.length);
        }
        for (int i = 0; i < n; i++) {
            if (!Double.isFinite(perceptions[i])) {
                throw new IllegalArgumentException("perception " + i + " must be finite, got " + perceptions[i]);
            }
        }
    }
}

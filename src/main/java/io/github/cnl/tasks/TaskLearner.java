package io.github.cnl.tasks;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.Exploitation;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerStatistics;
import java.util.Objects;

/**
 * The learner of a task: n perceptions to m &ge; 1 outputs, fed and asked with the task's vectors.
 * It wraps ONE {@link ContextLearner} of m outputs (one validity box, one confidence and one affine
 * model per output in each context; docs/SPECIFICATION.md), so that its statistics are that
 * learner's and an answer's outputs all come from the same answering context. With one output it
 * is exactly the configured learner. Not thread-safe, like the learner it holds.
 */
public final class TaskLearner {

    private final ContextLearner learner;

    /**
     * A new learner of m outputs.
     *
     * @param config the configuration of the learner; if it has one output and {@code outputs} is
     *     larger, its error margin is taken for every output
     * @param outputs the number m of outputs, at least 1
     * @throws IllegalArgumentException if {@code outputs < 1}, or the configuration has several
     *     outputs but not {@code outputs}
     */
    public TaskLearner(LearnerConfig config, int outputs) {
        Objects.requireNonNull(config, "config");
        if (outputs < 1) {
            throw new IllegalArgumentException("outputs must be >= 1, got " + outputs);
        }
        LearnerConfig c = config;
        if (config.outputs() != outputs) {
            if (config.outputs() != 1) {
                throw new IllegalArgumentException("config has " + config.outputs() + " outputs, but the task has "
                        + outputs);
            }
            c = config.toBuilder().outputs(outputs).errorMargin(config.errorMargin(0)).build();
        }
        this.learner = new ContextLearner(c);
    }

    private TaskLearner(ContextLearner learner) {
        this.learner = learner;
    }

    /**
     * Wraps a learner that already exists, such as one loaded from a model file.
     *
     * @param learner the learner (held, not copied)
     * @return a task learner answering with it
     */
    public static TaskLearner of(ContextLearner learner) {
        return new TaskLearner(Objects.requireNonNull(learner, "learner"));
    }

    /** {@return the number n of perceptions} */
    public int perceptions() {
        return learner.perceptions();
    }

    /** {@return the number m of outputs} */
    public int outputs() {
        return learner.outputs();
    }

    /**
     * Learns one exogenous learning situation: one learning cycle of the learner.
     *
     * @param perceptions n finite values (not modified)
     * @param outputs the m finite values of the outputs (not modified)
     * @throws IllegalArgumentException if a vector is malformed; nothing is learnt then
     */
    public void learn(double[] perceptions, double[] outputs) {
        checkOutputs(outputs);
        checkPerceptions(perceptions);
        learner.learn(perceptions, outputs);
    }

    /**
     * {@return the completed perceptions and the m predicted outputs of the answering context}
     *
     * @param query the perceptions given
     * @throws IllegalArgumentException if an index of the query is not a perception
     * @throws IllegalStateException if nothing was learnt yet
     */
    public Answer answer(Query query) {
        Objects.requireNonNull(query, "query");
        Exploitation e = learner.exploit(query.givenIndices(), query.givenValues());
        return new Answer(e.perceptions(), e.predictions());
    }

    /**
     * {@return the completed perceptions and the m predicted outputs of the context that the
     *     authors' original implementation chooses ({@link ContextLearner#exploitAsOriginal}: the
     *     perceptions not given keep the stale values of the last situation learnt)}
     *
     * @param query the perceptions given
     * @throws IllegalArgumentException if an index of the query is not a perception
     * @throws IllegalStateException if nothing was learnt yet
     */
    public Answer answerAsOriginal(Query query) {
        Objects.requireNonNull(query, "query");
        Exploitation e = learner.exploitAsOriginal(query.givenIndices(), query.givenValues());
        return new Answer(e.perceptions(), e.predictions());
    }

    /**
     * {@return the m predicted outputs}
     *
     * @param perceptions n finite values (not modified)
     * @throws IllegalArgumentException if the vector is malformed
     * @throws IllegalStateException if nothing was learnt yet
     */
    public double[] predict(double[] perceptions) {
        checkPerceptions(perceptions);
        return learner.predictAll(perceptions);
    }

    /** {@return the learner's counters} */
    public LearnerStatistics statistics() {
        return learner.statistics();
    }

    /** {@return the context learner (the live object)} */
    public ContextLearner learner() {
        return learner;
    }

    private void checkOutputs(double[] outputs) {
        Objects.requireNonNull(outputs, "outputs");
        int m = outputs();
        if (outputs.length != m) {
            throw new IllegalArgumentException("expected " + m + " outputs, got " + outputs.length);
        }
        for (int k = 0; k < m; k++) {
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

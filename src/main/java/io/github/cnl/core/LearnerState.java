package io.github.cnl.core;

import java.util.List;
import java.util.Objects;

/**
 * The complete state of a {@link ContextLearner}: what {@link ContextLearner#exportState()} gives
 * and {@link ContextLearner#fromState(LearnerState)} continues from exactly, so that a restored
 * learner makes the same decisions and random draws as the original would have. Persistence
 * formats write and read this record.
 *
 * @param config the configuration
 * @param nextContextId the id the next created context will take
 * @param randomState the state of the learner's {@link SeededRandom}
 * @param perceptionMin minimum seen of each perception (meaningless before the first situation)
 * @param perceptionMax maximum seen of each perception
 * @param oracleMin minimum oracle value seen
 * @param oracleMax maximum oracle value seen
 * @param referenceSpans the spans at the last full uselessness pass (ALGORITHM.md §3)
 * @param statistics the counters
 * @param contexts every living context, in creation order
 */
public record LearnerState(
        LearnerConfig config,
        long nextContextId,
        long[] randomState,
        double[] perceptionMin,
        double[] perceptionMax,
        double oracleMin,
        double oracleMax,
        double[] referenceSpans,
        LearnerStatistics statistics,
        List<ContextState> contexts) {

    /**
     * Copies the arrays and checks that every part has the configuration's dimension.
     *
     * @param config the configuration
     * @param nextContextId the id the next created context will take
     * @param randomState the state of the learner's {@link SeededRandom}
     * @param perceptionMin minimum seen of each perception (meaningless before the first situation)
     * @param perceptionMax maximum seen of each perception
     * @param oracleMin minimum oracle value seen
     * @param oracleMax maximum oracle value seen
     * @param referenceSpans the spans at the last full uselessness pass (ALGORITHM.md §3)
     * @param statistics the counters
     * @param contexts every living context, in creation order
     * @throws IllegalArgumentException if a part has not the configuration's number of perceptions,
     *     the context ids do not increase below {@code nextContextId}, or the statistics do not count
     *     as many living contexts as the state holds
     */
    public LearnerState {
        Objects.requireNonNull(config, "config");
        Objects.requireNonNull(statistics, "statistics");
        randomState = randomState.clone();
        perceptionMin = perceptionMin.clone();
        perceptionMax = perceptionMax.clone();
        referenceSpans = referenceSpans.clone();
        contexts = List.copyOf(contexts);
        int n = config.perceptions();
        if (perceptionMin.length != n || perceptionMax.length != n || referenceSpans.length != n) {
            throw new IllegalArgumentException("learner state: scales must have " + n + " perceptions, got "
                    + perceptionMin.length + ", " + perceptionMax.length + " and " + referenceSpans.length);
        }
        long previous = Long.MIN_VALUE;
        for (ContextState c : contexts) {
            if (c.start().length != n) {
                throw new IllegalArgumentException("learner state: context " + c.id() + " has "
                        + c.start().length + " perceptions, expected " + n);
            }
            if (c.id() <= previous || c.id() >= nextContextId) {
                throw new IllegalArgumentException("learner state: context ids must increase and be below "
                        + nextContextId + ", got " + c.id() + " after " + previous);
            }
            previous = c.id();
        }
        if (statistics.contextsAlive() != contexts.size()) {
            throw new IllegalArgumentException("learner state: statistics count " + statistics.contextsAlive()
                    + " contexts alive but the state holds " + contexts.size());
        }
    }

    /** @return the state of the learner's {@link SeededRandom} (a copy) */
    @Override
    public long[] randomState() {
        return randomState.clone();
    }

    /** @return the minimum seen of each perception (a copy) */
    @Override
    public double[] perceptionMin() {
        return perceptionMin.clone();
    }

    /** @return the maximum seen of each perception (a copy) */
    @Override
    public double[] perceptionMax() {
        return perceptionMax.clone();
    }

    /** @return the spans at the last full uselessness pass (a copy) */
    @Override
    public double[] referenceSpans() {
        return referenceSpans.clone();
    }
}

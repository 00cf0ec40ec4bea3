package io.github.cnl.core;

import io.github.cnl.amas.Agent;
import io.github.cnl.amas.Amas;
import io.github.cnl.amas.ExecutionPolicy;
import java.util.Collection;
import java.util.List;

/**
 * The AMAS a {@link ContextLearner} runs on: the population of {@link ContextAgent}s, the cycle
 * scheduling and the environment holding the learner's generator. Package-private, so that no user
 * can run a cycle, add a foreign agent or draw from the generator; its hooks hand the learning cycle
 * back to the learner, which holds the rules.
 */
final class LearnerAmas extends Amas<LearnerAmas, LearningEnvironment> {

    private final ContextLearner learner;

    LearnerAmas(ContextLearner learner, SeededRandom random) {
        super(new LearningEnvironment(random), ExecutionPolicy.TWO_PHASES);
        this.learner = learner;
    }

    /** @return the learner this system runs for */
    ContextLearner learner() {
        return learner;
    }

    @SuppressWarnings("unchecked")
    Collection<ContextAgent> contexts() {
        return (Collection<ContextAgent>) (Collection<?>) agents();
    }

    long nextContextId() {
        return nextAgentId();
    }

    void restore(long nextId, long cycleCount) {
        restoreCounters(nextId, cycleCount);
    }

    void commitAdditions() {
        applyPendingChanges();
    }

    @Override
    protected void onSystemCycleBegin() {
        learner.onSystemCycleBegin();
    }

    @Override
    protected List<ContextAgent> agentsToActivate() {
        return learner.agentsToActivate();
    }

    @Override
    protected void onSystemCycleEnd() {
        learner.onSystemCycleEnd();
    }

    @Override
    protected void onAgentAdded(Agent<LearnerAmas, LearningEnvironment> agent) {
        learner.index().add((ContextAgent) agent);
    }

    @Override
    protected void onAgentRemoved(Agent<LearnerAmas, LearningEnvironment> agent) {
        learner.index().remove((ContextAgent) agent);
    }
}

package io.github.cnl.tasks;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.core.SeededRandom;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * One learning episode of any task: a learner configuration, a task, a protocol and a seed.
 * {@link #run()} trains a {@link TaskLearner} on {@code protocol.learningCycles()} samples of the
 * task's exploration, then asks it for {@code protocol.exploitationCycles()} goals of the task's
 * goal sampling, each answered once (open loop, {@link LearningTask#answer}) and scored by
 * {@link LearningTask#error}.
 *
 * <p>Every random stream derives from the seed s: the exploration draws from
 * {@code new SeededRandom(SeededRandom.derive(s, 1))}, the goals from {@code derive(s, 2)}, and the
 * learner's seed is {@code derive(s, 3)} (it replaces the configuration's own seed). The same
 * episode therefore gives the same outcome, wall times aside, whatever else runs beside it.
 *
 * @param learner the learner's configuration, its seed already derived from {@code seed}
 * @param task the task
 * @param protocol the counts of cycles and attempts
 * @param seed the seed from which every random stream of the episode derives
 */
public record Episode(LearnerConfig learner, LearningTask task, Protocol protocol, long seed) {

    /** Index of the exploration stream derived from the episode's seed. */
    public static final long EXPLORATION_STREAM = 1;
    /** Index of the goal stream derived from the episode's seed. */
    public static final long GOAL_STREAM = 2;
    /** Index of the learner's seed derived from the episode's seed. */
    public static final long LEARNER_STREAM = 3;

    private static final double NANOS_PER_SECOND = 1e9;

    /**
     * Checks that the configuration fits the task and gives the learner its derived seed.
     *
     * @param learner the learner's configuration, with the task's number of perceptions; its seed
     *     is replaced by {@code SeededRandom.derive(seed, LEARNER_STREAM)}
     * @param task the task
     * @param protocol the counts of cycles and attempts
     * @param seed the seed from which every random stream of the episode derives
     * @throws IllegalArgumentException if the configuration's number of perceptions is not the task's
     */
    public Episode {
        Objects.requireNonNull(learner, "learner");
        Objects.requireNonNull(task, "task");
        Objects.requireNonNull(protocol, "protocol");
        if (learner.perceptions() != task.perceptions()) {
            throw new IllegalArgumentException("learner must have the task's " + task.perceptions()
                    + " perceptions (" + String.join(", ", task.perceptionNames()) + "), got " + learner.perceptions());
        }
        long derived = SeededRandom.derive(seed, LEARNER_STREAM);
        if (learner.seed() != derived) {
            learner = learner.toBuilder().seed(derived).build();
        }
    }

    /**
     * {@return this episode with another seed (and the learner's seed derived from it)}
     *
     * @param newSeed the seed of the new episode
     */
    public Episode withSeed(long newSeed) {
        return new Episode(learner, task, protocol, newSeed);
    }

    /**
     * Runs the episode.
     *
     * @return the error statistics, the learner's counters and the wall times
     * @throws IllegalArgumentException if the protocol asks for more than one attempt per goal: the
     *     closed loop is not run here
     */
    public EpisodeOutcome run() {
        return execute(false).outcome();
    }

    /**
     * Runs the episode and keeps the learner, the samples, the goals and the answers. Its
     * outcome equals that of {@link #run()}, wall times aside.
     *
     * @return the detailed run
     * @throws IllegalArgumentException if the protocol asks for more than one attempt per goal
     */
    public EpisodeTrace trace() {
        return execute(true);
    }

    /**
     * Runs the learning phase only, on the same stream as {@link #run()}: for a task learnt once
     * and exploited elsewhere (a user's table, a saved model).
     *
     * @return the learner after {@code protocol.learningCycles()} learning cycles
     */
    public TaskLearner learn() {
        TaskLearner taskLearner = new TaskLearner(learner, task.outputs());
        train(taskLearner, task.exploration(new SeededRandom(SeededRandom.derive(seed, EXPLORATION_STREAM))), null);
        return taskLearner;
    }

    private void train(TaskLearner taskLearner, VectorSource exploration, List<double[]> samples) {
        for (int cycle = 0; cycle < protocol.learningCycles(); cycle++) {
            double[] sample = exploration.next();
            taskLearner.learn(task.perceptions(sample), task.outputs(sample));
            if (samples != null) {
                samples.add(sample);
            }
        }
    }

    private EpisodeTrace execute(boolean detailed) {
        if (!protocol.openLoop()) {
            throw new IllegalArgumentException("protocol.attempts = " + protocol.attempts() + " asks for a closed loop;"
                    + " this runner executes each answer once (attempts = 1)");
        }
        TaskLearner taskLearner = new TaskLearner(learner, task.outputs());
        VectorSource exploration = task.exploration(new SeededRandom(SeededRandom.derive(seed, EXPLORATION_STREAM)));
        VectorSource goalSource = task.goals(new SeededRandom(SeededRandom.derive(seed, GOAL_STREAM)));

        List<double[]> samples = new ArrayList<>(detailed ? protocol.learningCycles() : 0);
        long start = System.nanoTime();
        train(taskLearner, exploration, detailed ? samples : null);
        long learnt = System.nanoTime();
        LearnerStatistics statistics = taskLearner.statistics();

        int count = protocol.exploitationCycles();
        List<double[]> goals = new ArrayList<>(detailed ? count : 0);
        List<Answer> answers = new ArrayList<>(detailed ? count : 0);
        double[] errors = new double[count];
        long exploitStart = System.nanoTime();
        for (int cycle = 0; cycle < count; cycle++) {
            double[] goal = goalSource.next();
            Answer answer = task.answer(taskLearner, task.query(goal));
            errors[cycle] = task.error(goal, answer);
            if (detailed) {
                goals.add(goal);
                answers.add(answer);
            }
        }
        long exploited = System.nanoTime();

        SampleSummary summary = SampleSummary.of(errors);
        EpisodeOutcome outcome = new EpisodeOutcome(summary.mean(), summary.median(), summary.std(), summary.p95(),
                statistics,
                (learnt - start) / NANOS_PER_SECOND, (exploited - exploitStart) / NANOS_PER_SECOND);
        return new EpisodeTrace(outcome, taskLearner, samples, goals, answers, detailed ? errors : new double[0]);
    }
}

package io.github.cnl.tasks.arm;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.Exploitation;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.core.SeededRandom;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * One learning experience of the arm study (paper §5, docs/SPECIFICATION.md §11): a learner is trained on
 * random postures of an arm of equal segments, then asked for postures reaching goals drawn in
 * the reachable zone; each answer is applied once, without correction, and scored by the goal
 * error E<sub>T</sub>.
 *
 * <p>Every random stream comes from the parameters' seed s: the exploration from
 * {@code SeededRandom.derive(s, 1)}, the goals from {@code derive(s, 2)} and the learner's seed is
 * {@code derive(s, 3)}, so the same parameters give the same result, wall times aside. Angles are
 * given to the learner in {@link AngleUnit#CENTIRADIAN}, the unit of the paper's error margin.
 */
public final class LearningExperience {

    /** Index of the exploration stream derived from the experience's seed. */
    public static final long EXPLORATION_STREAM = 1;
    /** Index of the goal stream derived from the experience's seed. */
    public static final long GOAL_STREAM = 2;
    /** Index of the learner's seed derived from the experience's seed. */
    public static final long LEARNER_STREAM = 3;

    private static final double NANOS_PER_SECOND = 1e9;

    private LearningExperience() {
    }

    /**
     * Runs one learning experience.
     *
     * @param parameters the arm, the learner's parameters, the protocol and the seed
     * @return the goal errors, the learner's counters at the end of the training and the wall times
     */
    public static ExperienceResult run(ExperienceParameters parameters) {
        return execute(parameters, false).result();
    }

    /**
     * Runs one learning experience and keeps what pictures need: the learner, the training end
     * points, the goals and the postures answered. Its result equals that of
     * {@link #run(ExperienceParameters)} with the same parameters, wall times aside.
     *
     * @param parameters the arm, the learner's parameters, the protocol and the seed
     * @return the detailed run
     */
    public static ExperienceRun runDetailed(ExperienceParameters parameters) {
        return execute(parameters, true);
    }

    /**
     * The learner's configuration for an experience: {@code joints + 1} perceptions, the
     * parameters' error margin, precision range, neighbourhood multiplier and endogenous weight, a
     * learning weight of {@link LearnerConfig#DEFAULT_LEARNING_WEIGHT} and the seed
     * {@code SeededRandom.derive(seed, LEARNER_STREAM)}; other settings at the learner's defaults.
     *
     * @param parameters the parameters of the experience
     * @return the configuration of its learner
     */
    public static LearnerConfig learnerConfig(ExperienceParameters parameters) {
        Objects.requireNonNull(parameters, "parameters");
        return LearnerConfig.builder()
                .perceptions(parameters.joints() + 1)
                .errorMargin(parameters.errorMargin())
                .precisionRange(parameters.precisionRange())
                .neighborhoodMultiplier(parameters.neighborhoodMultiplier())
                .endogenousWeight(parameters.endogenousWeight())
                .learningWeight(LearnerConfig.DEFAULT_LEARNING_WEIGHT)
                .seed(SeededRandom.derive(parameters.seed(), LEARNER_STREAM))
                .build();
    }

    private static ExperienceRun execute(ExperienceParameters p, boolean detailed) {
        Objects.requireNonNull(p, "parameters");
        PlanarArm arm = PlanarArm.equalSegments(p.joints(), p.armLength());
        InverseKinematicsTask task = new InverseKinematicsTask(arm, AngleUnit.CENTIRADIAN);
        ReachableZone zone = arm.reachableZone();
        Exploration exploration = new Exploration(p.joints(),
                new SeededRandom(SeededRandom.derive(p.seed(), EXPLORATION_STREAM)));
        SeededRandom goalRandom = new SeededRandom(SeededRandom.derive(p.seed(), GOAL_STREAM));
        ContextLearner learner = new ContextLearner(learnerConfig(p));

        List<Point2> endPoints = new ArrayList<>(detailed ? p.trainingCycles() : 0);
        long start = System.nanoTime();
        for (int cycle = 0; cycle < p.trainingCycles(); cycle++) {
            double[] posture = exploration.nextPosture();
            double[] perceptions = task.perceptions(posture);
            learner.learn(perceptions, task.oracle(posture));
            if (detailed) {
                endPoints.add(new Point2(perceptions[0], perceptions[1]));
            }
        }
        long learnt = System.nanoTime();
        LearnerStatistics statistics = learner.statistics();

        List<Point2> goals = new ArrayList<>(detailed ? p.exploitationCycles() : 0);
        List<double[]> postures = new ArrayList<>(detailed ? p.exploitationCycles() : 0);
        double[] errors = new double[p.exploitationCycles()];
        int[] goalIndices = InverseKinematicsTask.goalIndices();
        long exploitStart = System.nanoTime();
        for (int cycle = 0; cycle < errors.length; cycle++) {
            Point2 goal = zone.sample(p.goals(), goalRandom);
            Exploitation answer = learner.exploit(goalIndices, task.goal(goal));
            double[] posture = task.posture(answer);
            errors[cycle] = GoalError.normalized(goal, arm.endEffector(posture), zone);
            if (detailed) {
                goals.add(goal);
                postures.add(posture);
            }
        }
        long exploited = System.nanoTime();

        SampleSummary summary = SampleSummary.of(errors);
        ExperienceResult result = new ExperienceResult(p, summary.mean(), summary.median(), summary.std(),
                statistics.contextsAlive(), statistics.endogenousKept(), statistics.endogenousProposed(),
                statistics.meanNeighborhoodSize(), statistics.contextsCreated(), statistics.contextsDestroyed(),
                statistics.extensions(), statistics.goodPredictions(), statistics.badPredictions(),
                statistics.failedFits(), (learnt - start) / NANOS_PER_SECOND,
                (exploited - exploitStart) / NANOS_PER_SECOND);
        return new ExperienceRun(result, learner, arm, endPoints, goals, postures);
    }
}

package io.github.cnl.experiment;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.tasks.arm.TrainingSet;
import io.github.cnl.tasks.reach.ClosedLoop;
import io.github.cnl.tasks.reach.ForwardModel;
import io.github.cnl.tasks.reach.ReachSettings;
import io.github.cnl.tasks.reach.ReachableShell;
import io.github.cnl.tasks.reach.Reacher;
import java.util.Arrays;

/**
 * A sweep experience of the planar arm exploited through learnt Jacobians
 * ({@link Exploitation#JACOBIAN}): the postures and goals of the paper's experience of the same seed
 * ({@link ComparisonExperience#of}), learnt by a {@link Reacher} whose forward model is seeded from
 * stream {@value #FORWARD_STREAM} of the experience seed and whose inverse learner is the paper's
 * with the cell's parameters; each goal is reached by the closed loop in {@link ArmAxes#ATTEMPTS}
 * executions (1: the open loop), each execution learnt. The error is the one after the last attempt;
 * the learner's counts are the inverse learner's.
 */
final class JacobianSweepExperience {

    /** The stream of the experience seed the forward model's learner is seeded from. */
    static final long FORWARD_STREAM = 4;

    private JacobianSweepExperience() {
    }

    /**
     * @param cell a planar sweep cell
     * @param seed the experience's seed
     * @return its values under the sweep's metric names
     */
    static Measures run(Cell cell, long seed) {
        ComparisonExperience data = ComparisonExperience.of(cell, seed);
        PlanarArm arm = data.arm();
        LearnerInverseModel.Parameters inverse = new LearnerInverseModel.Parameters(cell.get(ArmAxes.PRECISION),
                cell.get(ArmAxes.NEIGHBORHOOD), cell.get(ArmAxes.ERROR_MARGIN), cell.get(ArmAxes.ENDOGENOUS_WEIGHT),
                LearnerInverseModel.learnerSeed(seed));
        Reacher reacher = Reacher.builder(arm.joints(), 2)
                .forwardModel(ForwardModel.Settings.defaults(SeededRandom.derive(seed, FORWARD_STREAM)))
                .inverseLearner(inverse)
                .reach(ReachSettings.builder().attempts(cell.get(ArmAxes.ATTEMPTS)).build()).build();
        long t0 = System.nanoTime();
        TrainingSet training = data.training();
        for (int i = 0; i < training.size(); i++) {
            double[] p = training.posture(i);
            reacher.learn(p, arm.position(p));
        }
        long t1 = System.nanoTime();
        ClosedLoop loop = reacher.closedLoop(arm::position, ReachableShell.of(arm));
        double[] errors = new double[data.goals().size()];
        for (int i = 0; i < errors.length; i++) {
            Point2 g = data.goals().get(i);
            errors[i] = loop.reach(new double[] {g.x(), g.y()}).finalError();
        }
        long t2 = System.nanoTime();
        MeanStd summary = MeanStd.of(errors);
        return ArmStudies.measures(summary.mean(), median(errors), summary.std(),
                reacher.inverseLearner().orElseThrow().statistics(), (t1 - t0) * 1e-9, (t2 - t1) * 1e-9);
    }

    private static double median(double[] values) {
        double[] s = values.clone();
        Arrays.sort(s);
        int n = s.length;
        return n % 2 == 1 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
    }
}

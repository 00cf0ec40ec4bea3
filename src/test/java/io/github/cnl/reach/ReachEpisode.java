package io.github.cnl.reach;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.arm.GoalError;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.tasks.arm.InverseModel;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.tasks.arm.ReachableZone;
import io.github.cnl.tasks.arm.TrainingSet;
import java.util.ArrayList;
import java.util.List;

/**
 * One episode of the reaching studies, on the seed plan of the comparisons: from the episode
 * seed s, training postures from {@code derive(s, 1)} ({@link TrainingSet#forEpisode}), goals
 * from {@code derive(s, 2)} (uniform over the area), the paper's learner seeded with
 * {@code derive(s, 3)}; the forward model's learner is seeded from {@code derive(s, 4)}.
 */
final class ReachEpisode {

    /** The stream of the forward model's seed. */
    static final long FORWARD_STREAM = 4;

    final PlanarArm arm;
    final TrainingSet data;
    final List<Point2> goals;
    final long seed;

    ReachEpisode(int joints, int training, int goalCount, long seed) {
        this.arm = PlanarArm.equalSegments(joints);
        this.seed = seed;
        this.data = TrainingSet.forEpisode(arm, training, seed);
        SeededRandom rng = new SeededRandom(SeededRandom.derive(seed, 2));
        ReachableZone zone = arm.reachableZone();
        this.goals = new ArrayList<>(goalCount);
        for (int i = 0; i < goalCount; i++) {
            goals.add(zone.sample(GoalSampling.AREA, rng));
        }
    }

    /** @return the episode seed of episode {@code e} of an arm, as the comparisons derive it */
    static long seed(long base, int joints, int e) {
        return SeededRandom.derive(base, joints, e);
    }

    /** @return the forward model's seed */
    long forwardSeed() {
        return SeededRandom.derive(seed, FORWARD_STREAM);
    }

    /** @return the paper's learner's parameters at a neighbourhood multiplier, ρ = 3 %, ε = 1 */
    LearnerInverseModel.Parameters paperParameters(double kN) {
        return new LearnerInverseModel.Parameters(0.03, kN, 1, 0.1, LearnerInverseModel.learnerSeed(seed));
    }

    /** Gives every training situation to a reacher. */
    void train(Reacher reacher) {
        for (int i = 0; i < data.size(); i++) {
            double[] p = data.posture(i);
            reacher.learn(p, arm.position(p));
        }
    }

    /** @return the mean goal error, fraction of the diameter, of an inverse model trained on the data */
    double meanError(InverseModel model) {
        model.train(data);
        double sum = 0;
        for (Point2 g : goals) {
            sum += GoalError.normalized(g, arm.endEffector(model.solve(g)), arm.reachableZone());
        }
        return sum / goals.size();
    }

    /** @return the mean goal error of the open-loop Jacobian exploitation of a trained reacher */
    double meanOpenLoopError(Reacher reacher) {
        double sum = 0;
        for (Point2 g : goals) {
            double[] goal = {g.x(), g.y()};
            sum += GoalError.normalized(g, arm.endEffector(reacher.openLoop().solve(goal)), arm.reachableZone());
        }
        return sum / goals.size();
    }

    /** @return for each attempt k, the mean over goals of the error after k attempts of the closed loop */
    double[] meanClosedLoopErrors(Reacher reacher, int attempts) {
        ClosedLoop loop = reacher.closedLoop(arm::position, ReachableShell.of(arm));
        double[] sum = new double[attempts];
        for (Point2 g : goals) {
            ReachResult r = loop.reach(new double[] {g.x(), g.y()});
            for (int k = 1; k <= attempts; k++) {
                sum[k - 1] += r.errorAfter(k);
            }
        }
        for (int k = 0; k < attempts; k++) {
            sum[k] /= goals.size();
        }
        return sum;
    }
}

package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.arm.GoalError;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.tasks.arm.TrainingSet;
import org.junit.jupiter.api.Test;

/**
 * What the Jacobian exploitation claims, on paired seeds (the same training postures and goals for
 * both methods), each by several standard errors of the paired differences. The seeds are none the
 * parameters were chosen on.
 */
class ReachingClaimsTest {

    private static final long BASE_SEED = 8101;
    private static final int TRAINING = 1000;

    @Test
    void theJacobianExploitation_beatsThePapersExploitation_atTwoThreeAndSixJoints() {
        int[] joints = {2, 3, 6};
        double[] paperKn = {4, 6, 8};
        for (int c = 0; c < joints.length; c++) {
            int n = joints[c];
            PlanarArm arm = PlanarArm.equalSegments(n);
            PairedDifferences d = new PairedDifferences();
            for (int e = 0; e < 2; e++) {
                long seed = SeededRandom.derive(BASE_SEED, n, e);
                LearnerInverseModel paper = new LearnerInverseModel("learner", arm,
                        new LearnerInverseModel.Parameters(0.03, paperKn[c], 1, 0.1, LearnerInverseModel.learnerSeed(seed)));
                paper.train(TrainingSet.forEpisode(arm, TRAINING, seed));
                Reacher reacher = Reacher.builder(n, 2).forwardModel(ForwardModel.Settings.defaults(seed)).build();
                Arms.train(reacher, arm, TRAINING, seed);
                for (double[] g : Arms.goals(arm, 100, 1, SeededRandom.derive(seed, 2))) {
                    Point2 goal = new Point2(g[0], g[1]);
                    double theirs = GoalError.normalized(goal, arm.endEffector(paper.solve(goal)), arm.reachableZone());
                    double ours = Vectors.distance(g, arm.position(reacher.openLoop().solve(g))) / 100;
                    d.add(theirs - ours);
                }
            }
            assertTrue(d.mean() > 4 * d.standardError(), n + " joints: " + d);
        }
    }

    @Test
    void theClosedLoopsMeanError_fallsWithEachAttempt() {
        for (int n : new int[] {3, 10}) {
            PlanarArm arm = PlanarArm.equalSegments(n);
            PairedDifferences first = new PairedDifferences();
            PairedDifferences second = new PairedDifferences();
            for (int e = 0; e < 2; e++) {
                long seed = SeededRandom.derive(BASE_SEED + 1, n, e);
                Reacher reacher = Reacher.builder(n, 2).forwardModel(ForwardModel.Settings.defaults(seed))
                        .reach(ReachSettings.builder().attempts(3).build()).build();
                Arms.train(reacher, arm, TRAINING, seed);
                ClosedLoop loop = reacher.closedLoop(arm::position, ReachableShell.of(arm));
                for (double[] g : Arms.goals(arm, 60, 1, SeededRandom.derive(seed, 2))) {
                    ReachResult r = loop.reach(g);
                    first.add(r.errorAfter(1) - r.errorAfter(2));
                    second.add(r.errorAfter(2) - r.errorAfter(3));
                }
            }
            assertTrue(first.mean() > 4 * first.standardError(), n + " joints, attempt 1 to 2: " + first);
            assertTrue(second.mean() > 4 * second.standardError(), n + " joints, attempt 2 to 3: " + second);
        }
    }
}

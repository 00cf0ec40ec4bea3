package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.chain.ChainTask;
import io.github.cnl.tasks.chain.KinematicChain;
import org.junit.jupiter.api.Test;

class KinematicDampedLeastSquaresTest {

    @Test
    void aRobotsGoalsAreReachedWithinItsLimitsFromFarStarts() {
        ChainTask task = ChainTask.bundled("iiwa14", null);
        KinematicChain chain = task.chain();
        JointLimits limits = chain.jointLimits();
        KinematicDampedLeastSquares dls = new KinematicDampedLeastSquares(chain, 2 * chain.totalLength());
        VectorSource starts = task.exploration(new SeededRandom(11));
        VectorSource goals = task.goals(new SeededRandom(12));
        int within = 0;
        for (int g = 0; g < 40; g++) {
            double[] goal = goals.next();
            double[] q = dls.solve(starts.next(), goal);
            assertTrue(limits.contains(q), "goal " + g);
            within += KinematicDampedLeastSquares.distance(goal, chain.position(q)) <= 1e-5 ? 1 : 0;
        }
        assertTrue(within >= 30, within + " of 40 goals within 10 um from random starts");
    }

    @Test
    void aStartOutsideTheLimitsIsBroughtInFirst() {
        ChainTask task = ChainTask.bundled("panda", null);
        KinematicChain chain = task.chain();
        KinematicDampedLeastSquares dls = new KinematicDampedLeastSquares(chain, 2 * chain.totalLength());
        double[] start = {4, 0, 0, 1, 0, -1, 0};
        double[] goal = chain.position(chain.jointLimits().clamp(start));
        assertArrayEquals(chain.jointLimits().clamp(start), dls.solve(start, goal), 0);
    }

    @Test
    void anArmWithoutLimitsIsSearchedFreely() {
        SpatialArm arm = SpatialArm.of(4);
        KinematicDampedLeastSquares dls = new KinematicDampedLeastSquares(arm, 100);
        double[] goal = arm.position(new double[] {4, 0.5, -0.5, 0.3});
        double[] q = dls.solve(new double[] {3.5, 0.4, -0.4, 0.2}, goal);
        assertTrue(KinematicDampedLeastSquares.distance(goal, arm.position(q)) <= 1e-7);
    }
}

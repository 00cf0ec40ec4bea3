package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.arm.JointLimits;
import io.github.cnl.tasks.chain.ChainTask;
import io.github.cnl.tasks.chain.KinematicChain;
import java.util.List;
import java.util.SplittableRandom;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import org.junit.jupiter.api.Test;

class ReachWithinLimitsTest {

    private static final ChainTask PANDA = ChainTask.bundled("panda", null);

    @Property(tries = 300)
    void anActiveSetStepEndsWithinTheLimitsAndIsThePlainStepWhenNoJointLeaves(@ForAll long seed) {
        SplittableRandom rng = new SplittableRandom(seed);
        int n = 7;
        double[] lower = new double[n];
        double[] upper = new double[n];
        double[] base = new double[n];
        double[][] j = new double[3][n];
        for (int k = 0; k < n; k++) {
            lower[k] = -rng.nextDouble(0.05, 2);
            upper[k] = rng.nextDouble(0.05, 2);
            base[k] = rng.nextDouble(lower[k], upper[k]);
            for (int a = 0; a < 3; a++) {
                j[a][k] = rng.nextDouble(-1, 1);
            }
        }
        JointLimits limits = new JointLimits(lower, upper);
        double[] error = {rng.nextDouble(-3, 3), rng.nextDouble(-3, 3), rng.nextDouble(-3, 3)};
        DampedStep damped = new DampedStep(n, 3);
        double[] plain = new double[n];
        damped.step(j, error, 0.1, plain);
        double[] within = new double[n];
        damped.stepWithin(j, error, 0.1, base, limits, within);
        double[] to = base.clone();
        double[] plainTo = base.clone();
        for (int k = 0; k < n; k++) {
            to[k] += within[k];
            plainTo[k] += plain[k];
        }
        for (int k = 0; k < n; k++) {
            assertTrue(to[k] >= lower[k] - 1e-15 && to[k] <= upper[k] + 1e-15, "joint " + k);
        }
        if (limits.contains(plainTo)) {
            assertArrayEquals(plain, within, 0);
        }
    }

    @Test
    void theOpenAndTheClosedLoopOfARobotOnlyProposePosturesWithinItsLimits() {
        KinematicChain chain = PANDA.chain();
        JointLimits limits = chain.jointLimits();
        Reacher reacher = Reacher.builder(7, 3).jacobians(Reacher.JacobianSource.SAMPLES).limits(limits)
                .reach(ReachSettings.builder().damping(0.1).attempts(8).build()).build();
        VectorSource babble = PANDA.exploration(new SeededRandom(5));
        for (int i = 0; i < 400; i++) {
            double[] q = babble.next();
            reacher.learn(q, chain.position(q));
        }
        int[] outside = {0};
        ClosedLoop loop = reacher.closedLoop(q -> {
            outside[0] += limits.contains(q) ? 0 : 1;
            return chain.position(q);
        }, new ReachableShell(3, 0, chain.totalLength()));
        VectorSource goals = PANDA.goals(new SeededRandom(6));
        for (int g = 0; g < 30; g++) {
            double[] goal = goals.next();
            assertTrue(limits.contains(reacher.openLoop().solve(goal)));
            assertTrue(limits.contains(loop.reach(goal).posture()));
        }
        assertTrue(outside[0] == 0, outside[0] + " executed postures outside the limits");
    }

    @Test
    void withTheExactJacobianTheLoopReachesARobotsGoalsWithinItsLimits() {
        KinematicChain chain = PANDA.chain();
        JointLimits limits = chain.jointLimits();
        SampleStore store = new SampleStore(7, 3);
        VectorSource babble = PANDA.exploration(new SeededRandom(7));
        for (int i = 0; i < 300; i++) {
            double[] q = babble.next();
            store.learn(q, chain.position(q));
        }
        double diameter = 2 * chain.totalLength();
        ReachSettings settings = ReachSettings.builder().damping(0.05).attempts(30).tolerance(1e-4 / diameter).build();
        ClosedLoop loop = new ClosedLoop(new JacobianExploitation(store, new ExactJacobian(chain), settings, limits),
                chain::position, new ReachableShell(3, 0, chain.totalLength()), List.of());
        VectorSource goals = PANDA.goals(new SeededRandom(8));
        int within = 0;
        for (int g = 0; g < 40; g++) {
            ReachResult r = loop.reach(goals.next());
            assertTrue(limits.contains(r.posture()));
            within += r.finalError() * diameter <= 1e-4 ? 1 : 0;
        }
        assertTrue(within >= 36, within + " of 40 goals within 0.1 mm");
    }
}

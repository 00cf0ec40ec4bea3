package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.arm.JointLimits;
import io.github.cnl.tasks.chain.ChainTask;
import io.github.cnl.tasks.chain.KinematicChain;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;

/** The closed loop of learnt Jacobians on chains of the tests' own ({@link TestChains}), within their limits. */
class ClosedLoopOnChainsTest {

    private static Reacher babbled(ChainTask task, int count, long seed, int attempts) {
        KinematicChain chain = task.chain();
        Reacher reacher = Reacher.builder(chain.joints(), 3).jacobians(Reacher.JacobianSource.SAMPLES)
                .limits(chain.jointLimits())
                .reach(ReachSettings.builder().damping(0.1).attempts(attempts).build()).build();
        VectorSource babble = task.exploration(new SeededRandom(seed));
        for (int i = 0; i < count; i++) {
            double[] q = babble.next();
            reacher.learn(q, chain.position(q));
        }
        return reacher;
    }

    @Test
    void onASevenJointChainTheLoopKeepsConvergingPastItsFifthExecution() {
        ChainTask task = TestChains.task("offset7");
        KinematicChain chain = task.chain();
        Reacher reacher = babbled(task, 1500, 31, 12);
        ClosedLoop loop = reacher.closedLoop(chain::position, new ReachableShell(3, 0, chain.totalLength()));
        VectorSource goals = task.goals(new SeededRandom(32));
        double diameter = 2 * chain.totalLength();
        int within = 0;
        int count = 40;
        for (int g = 0; g < count; g++) {
            within += loop.reach(goals.next()).finalError() * diameter <= 1e-3 ? 1 : 0;
        }
        // With the exact multi-secant correction (no weighing of the chords) about half were.
        assertTrue(within >= 30, within + " of " + count + " goals within 1 mm after 12 executions");
    }

    @Provide
    Arbitrary<String> robots() {
        return Arbitraries.of(TestChains.NAMES);
    }

    @Property(tries = 12)
    void everyExecutedAndReturnedPostureIsWithinTheLimits(@ForAll("robots") String robot,
            @ForAll @IntRange(min = 20, max = 400) int samples, @ForAll @IntRange(min = 1, max = 15) int attempts,
            @ForAll long seed) {
        ChainTask task = TestChains.task(robot);
        KinematicChain chain = task.chain();
        JointLimits limits = chain.jointLimits();
        Reacher reacher = babbled(task, samples, seed, attempts);
        int[] outside = {0};
        ClosedLoop loop = reacher.closedLoop(q -> {
            outside[0] += limits.contains(q) ? 0 : 1;
            return chain.position(q);
        }, new ReachableShell(3, 0, chain.totalLength()));
        VectorSource goals = task.goals(new SeededRandom(SeededRandom.derive(seed, 1)));
        for (int g = 0; g < 4; g++) {
            double[] goal = goals.next();
            assertTrue(limits.contains(reacher.openLoop().solve(goal)));
            assertTrue(limits.contains(loop.reach(goal).posture()));
        }
        assertTrue(outside[0] == 0, outside[0] + " executed postures outside the limits");
    }
}

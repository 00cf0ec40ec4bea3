package io.github.cnl.example;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.arm.Exploration;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.reach.ClosedLoop;
import io.github.cnl.reach.ReachResult;
import io.github.cnl.reach.ReachSettings;
import io.github.cnl.reach.Reacher;
import io.github.cnl.reach.ReachableSet;
import java.util.Locale;

/**
 * A robot's closed loop with cnl as a library: a 6-joint planar arm babbles 1000 random postures and
 * learns where each one lands (a forward model of context agents); then, for each of 100 goals, it
 * executes the answer of its learnt local Jacobians, observes where the hand landed, learns that
 * and tries again, three attempts in all. It prints the mean goal error after the first and after
 * the last attempt, in % of the reach diameter, and exits with status 1 if the loop did not improve
 * on its first attempt.
 */
public final class ClosedLoopReaching {

    private static final int JOINTS = 6;
    private static final int BABBLING = 1000;
    private static final int GOALS = 100;
    private static final int ATTEMPTS = 3;

    private ClosedLoopReaching() {
    }

    /**
     * @param args unused
     */
    public static void main(String[] args) {
        PlanarArm arm = PlanarArm.equalSegments(JOINTS);
        Reacher reacher = Reacher.builder(arm.joints(), arm.taskDimension())
                .reach(ReachSettings.builder().attempts(ATTEMPTS).build()).build();
        Exploration babbling = new Exploration(JOINTS, new SeededRandom(1));
        for (int i = 0; i < BABBLING; i++) {
            double[] posture = babbling.nextPosture();
            reacher.learn(posture, arm.position(posture)); // the arm moves, the hand is observed
        }
        // arm::position is the world: where an executed posture lands; the loop learns every landing
        ClosedLoop loop = reacher.closedLoop(arm::position, ReachableSet.of(arm));
        SeededRandom goals = new SeededRandom(2);
        double first = 0;
        double last = 0;
        for (int g = 0; g < GOALS; g++) {
            Point2 goal = arm.reachableZone().sample(GoalSampling.AREA, goals);
            ReachResult result = loop.reach(new double[] {goal.x(), goal.y()});
            first += result.errorAfter(1) / GOALS;
            last += result.finalError() / GOALS;
        }
        System.out.printf(Locale.ROOT, "%d joints, %d babbled postures: mean error %.3f %% after one attempt,"
                + " %.3f %% after %d%n", JOINTS, BABBLING, 100 * first, 100 * last, ATTEMPTS);
        if (!(last < first)) {
            System.exit(1);
        }
    }
}

package io.github.cnl.studies;

import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import java.util.Arrays;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * Why cooperation stops helping from 10 joints on is not that the last segment is too short to
 * matter (the paper's reading): with θ_1..θ_{n−1} from the answering context, the best θ_n puts
 * the end effector on the circle of radius l_n around joint n at the point nearest the goal, and
 * that floor is still about 30 % below the error of the answers at 20 and 30 joints. The test
 * asserts a cut of more than 20 % (mean − 2 SE over 8 episodes; measured 29-30 %, at least 7
 * standard errors clear, at base seeds 2026, 3 and 11; {@code -Dcnl.claims.seed=N} for others).
 */
class LastAngleFloorTest {

    private static final long BASE_SEED = Long.getLong("cnl.claims.seed", 2026);
    private static final int EPISODES = 8;

    /** 1 − (error with the best θ_n) / (error as answered), over one episode's goals. */
    private static double cut(int joints, long seed) {
        EpisodeRun run = LearningEpisode.runDetailed(EpisodeParameters.builder().joints(joints)
                .precisionRange(0.03).neighborhoodMultiplier(0).seed(seed).build());
        PlanarArm arm = run.arm();
        double last = arm.segmentLength(joints - 1);
        double[] xs = new double[joints + 1];
        double[] ys = new double[joints + 1];
        double answered = 0;
        double floor = 0;
        for (int g = 0; g < run.goals().size(); g++) {
            Point2 goal = run.goals().get(g);
            double[] posture = run.reachedPostures().get(g);
            arm.jointPositions(posture, xs, ys);
            Point2 end = arm.endEffector(posture);
            answered += Math.hypot(goal.x() - end.x(), goal.y() - end.y());
            floor += Math.abs(Math.hypot(goal.x() - xs[joints - 1], goal.y() - ys[joints - 1]) - last);
        }
        return 1 - floor / answered;
    }

    @ParameterizedTest
    @ValueSource(ints = {20, 30})
    void aPerfectLastAngle_wouldStillCutTheErrorByMoreThanAFifth(int joints) {
        double[] cuts = new double[EPISODES];
        for (int e = 0; e < EPISODES; e++) {
            cuts[e] = cut(joints, SeededRandom.derive(BASE_SEED, e));
        }
        double mean = Arrays.stream(cuts).average().orElseThrow();
        double se = Math.sqrt(Arrays.stream(cuts).map(c -> (c - mean) * (c - mean)).sum() / (EPISODES - 1)
                / EPISODES);
        assertTrue(mean - 2 * se > 0.2, joints + " joints: the best last angle cuts the error by " + mean
                + " ± " + se + " (SE), " + Arrays.toString(cuts));
    }
}

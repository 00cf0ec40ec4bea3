package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.Episode;
import java.util.List;
import org.junit.jupiter.api.Test;

class NearestNeighborInverseModelTest {

    private final PlanarArm arm = PlanarArm.equalSegments(3, 50);

    @Test
    void solve_goalOnATrainingEndPoint_returnsThatPostureWithZeroError() {
        TrainingSet data = TrainingSet.forEpisode(arm, 300, 5);
        NearestNeighborInverseModel nn = new NearestNeighborInverseModel();
        nn.train(data);
        for (int i : new int[] {0, 17, 150, 299}) {
            Point2 goal = data.endPoint(i);
            double[] answer = nn.solve(goal);
            assertArrayEquals(data.posture(i), answer, "posture " + i);
            assertEquals(0.0, GoalError.normalized(goal, arm.endEffector(answer), arm.reachableZone()));
        }
    }

    @Test
    void solve_twoPosturesWithTheSameEndPoint_returnsTheEarlierOne() {
        // the elbow-up and elbow-down postures of a 2-joint arm reach the same point exactly
        PlanarArm two = PlanarArm.equalSegments(2, 2);
        double[] far = {Math.PI / 2, Math.PI / 2};
        double[] up = {0, Math.PI / 2};
        double[] down = {Math.PI / 2, -Math.PI / 2};
        TrainingSet data = new TrainingSet(two, List.of(far, down, up));
        assertEquals(data.endPoint(1), data.endPoint(2), "the test's premise");
        NearestNeighborInverseModel nn = new NearestNeighborInverseModel();
        nn.train(data);
        assertEquals(1, nn.nearestIndex(new Point2(1.1, 1.0)));
        assertArrayEquals(down, nn.solve(new Point2(1.1, 1.0)));
    }

    /**
     * The expected nearest-neighbour distance, bounded from the density of the end points.
     *
     * <p>The exploration draws θ1 uniformly, so the end points are spread symmetrically about the
     * base and their density depends on the radius only. Let α be the smallest ratio, over 20
     * annuli of equal area, of the fraction of end points in the annulus to its fraction of the
     * disk's area, measured on 200 000 independent postures; the density is then at least
     * α N / (π R²) per unit area for N postures, at that resolution. For a goal g of the disk, at
     * least half of a small disk B(g, r) lies in the zone, so the number of end points within r of g
     * is Poisson-like with mean at least N α r² / (2 R²) and P(d &gt; r) &le; exp(−N α r² / (2 R²)).
     * Integrating, E[d] &le; R sqrt(π / (2 N α)) for every goal, the worst one being on the border;
     * so the mean E_T over goals is at most that over D = 2R. With α ≈ 0.85 the bound is about 2.2 %
     * for N = 1000 and R = 50; an interior goal, with a whole disk B(g, r) in the zone, expects only
     * 1/√2 of it, and a sample of 200 goals averages the distances to within a few per cent.
     */
    @Test
    void meanError_1000Postures3JointsRadius50_isBelowTheDensityBound() {
        int n = 1000;
        double radius = 50;
        int annuli = 20;
        Exploration density = new Exploration(3, new SeededRandom(SeededRandom.derive(11, 99)));
        int samples = 200_000;
        int[] counts = new int[annuli];
        for (int i = 0; i < samples; i++) {
            double r = arm.endEffector(density.nextPosture()).norm();
            int k = (int) Math.min(annuli - 1, Math.floor(r * r / (radius * radius) * annuli));
            counts[k]++;
        }
        double alpha = Double.POSITIVE_INFINITY;
        for (int c : counts) {
            alpha = Math.min(alpha, (double) c / samples * annuli);
        }
        double bound = radius * Math.sqrt(Math.PI / (2 * n * alpha)) / (2 * radius);
        assertTrue(alpha > 0.5 && bound < 0.05, "alpha = " + alpha + ", bound = " + bound);

        NearestNeighborInverseModel nn = new NearestNeighborInverseModel();
        nn.train(TrainingSet.forEpisode(arm, n, 11));
        ReachableZone zone = arm.reachableZone();
        SeededRandom goals = new SeededRandom(SeededRandom.derive(11, Episode.GOAL_STREAM));
        double meanError = 0;
        for (int i = 0; i < 200; i++) {
            Point2 goal = zone.sample(GoalSampling.AREA, goals);
            meanError += GoalError.normalized(goal, arm.endEffector(nn.solve(goal)), zone) / 200;
        }
        assertTrue(meanError <= bound, "mean E_T = " + meanError + ", bound = " + bound);
        assertTrue(meanError > 0, "the goals are not training end points");
    }

    @Test
    void solve_beforeTraining_throws() {
        NearestNeighborInverseModel nn = new NearestNeighborInverseModel();
        assertEquals("nearest-neighbour must be trained before it solves",
                assertThrows(IllegalStateException.class, () -> nn.solve(Point2.ORIGIN)).getMessage());
        assertEquals("nearest-neighbour", nn.name());
    }

    @Test
    void train_again_replacesTheData() {
        NearestNeighborInverseModel nn = new NearestNeighborInverseModel();
        TrainingSet first = TrainingSet.forEpisode(arm, 20, 1);
        TrainingSet second = TrainingSet.forEpisode(arm, 20, 2);
        nn.train(first);
        nn.train(second);
        assertEquals(second, nn.data());
        assertArrayEquals(second.posture(3), nn.solve(second.endPoint(3)));
    }
}

package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.chain.ChainTask;
import io.github.cnl.tasks.chain.KinematicChain;
import java.util.Arrays;
import org.junit.jupiter.api.Test;

/**
 * The chain's structure fitted to stored situations: on revolute chains of the tests' own (not the
 * bundled robots) it finds the Jacobian that the local affine fit over the same neighbours misses
 * by half, at stored postures and between them, around each posture when too few situations are
 * stored; with a sliding joint the structure slides there, and the closed loop keeps within the
 * joint limits; fitted once over enough
 * situations it is the whole chain's, exact anywhere and answered with support 0, and a function of
 * the stored situations alone (whatever was asked before, refitted as they grow), and found
 * through millimetres of noise, and the open loop solves on it as on an exact model; the same data
 * give the same answer; a task of other than 3 coordinates is refused.
 */
class ChainJacobianTest {

    @Test
    void onRevoluteChains_findsTheJacobian_thatTheAffineFitMisses() {
        for (String name : new String[] {"offset7", "snake6"}) {
            ChainTask task = TestChains.task(name);
            KinematicChain chain = task.chain();
            SampleStore store = stored(task, 1500, 3);
            ChainJacobian structured = new ChainJacobian(store, FitSettings.SAMPLES_DEFAULT);
            SampleJacobian affine = new SampleJacobian(store, FitSettings.SAMPLES_DEFAULT);
            VectorSource between = task.exploration(new SeededRandom(4));
            double[] chainErrors = new double[20];
            double[] affineErrors = new double[20];
            for (int t = 0; t < 20; t++) {
                double[] q = t % 2 == 0 ? store.posture(t * 61) : between.next();
                double[][] exact = chain.jacobian(q);
                chainErrors[t] = relative(structured.at(q).matrix(), exact);
                affineErrors[t] = relative(affine.at(q).matrix(), exact);
            }
            Arrays.sort(chainErrors);
            Arrays.sort(affineErrors);
            assertTrue(affineErrors[10] > 0.3, name + ": the affine fit's median error " + affineErrors[10]);
            assertTrue(chainErrors[17] < 1e-3, name + ": the structure's errors " + Arrays.toString(chainErrors));
        }
    }

    @Test
    void overEnoughSituations_theWholeChainsStructure_isExactAnywhere_withSupportZero() {
        for (String name : new String[] {"offset7", "snake6"}) {
            ChainTask task = TestChains.task(name);
            SampleStore store = stored(task, 300, 11);
            ChainJacobian structured = new ChainJacobian(store, FitSettings.SAMPLES_DEFAULT);
            VectorSource anywhere = task.exploration(new SeededRandom(12));
            for (int t = 0; t < 20; t++) {
                double[] q = anywhere.next();
                LocalJacobian j = structured.at(q);
                assertEquals(0, j.support(), name + ": the whole chain's structure holds everywhere");
                double e = relative(j.matrix(), task.chain().jacobian(q));
                assertTrue(e < 1e-5, name + ": relative error " + e + " at posture " + t);
            }
        }
    }

    @Test
    void withNoisyPositions_theWholeChainsStructure_isFittedToAllOfThem_andItsJacobianIsNearlyExact() {
        ChainTask task = TestChains.task("offset7");
        KinematicChain chain = task.chain();
        SampleStore store = new SampleStore(chain.joints(), 3);
        VectorSource postures = task.exploration(new SeededRandom(16));
        java.util.Random noise = new java.util.Random(17);
        for (int i = 0; i < 1100; i++) {
            double[] q = postures.next();
            double[] x = chain.position(q);
            for (int c = 0; c < 3; c++) {
                x[c] += 1e-3 * noise.nextGaussian();
            }
            store.learn(q, x);
        }
        ChainJacobian structured = new ChainJacobian(store, FitSettings.SAMPLES_DEFAULT);
        VectorSource anywhere = task.exploration(new SeededRandom(18));
        for (int t = 0; t < 10; t++) {
            double[] q = anywhere.next();
            LocalJacobian j = structured.at(q);
            assertEquals(0, j.support(), "millimetres of noise on a chain of a metre still make its structure");
            double e = relative(j.matrix(), chain.jacobian(q));
            assertTrue(e < 1e-2, "relative error " + e + " at posture " + t);
        }
    }

    @Test
    void belowTwiceTheNeighbours_theStructureIsFittedAroundEachPosture_andBeatsTheAffineFit() {
        ChainTask task = TestChains.task("offset7");
        SampleStore store = stored(task, 120, 19);
        ChainJacobian structured = new ChainJacobian(store, FitSettings.SAMPLES_DEFAULT);
        SampleJacobian affine = new SampleJacobian(store, FitSettings.SAMPLES_DEFAULT);
        double chainError = 0;
        double affineError = 0;
        for (int t = 0; t < 10; t++) {
            double[] q = store.posture(t * 11);
            LocalJacobian j = structured.at(q);
            assertTrue(j.support() > 0, "a fit around the posture, not the whole chain's");
            chainError += relative(j.matrix(), task.chain().jacobian(q));
            affineError += relative(affine.at(q).matrix(), task.chain().jacobian(q));
        }
        assertTrue(chainError < 0.5 * affineError, "structure " + chainError + ", affine " + affineError);
    }

    @Test
    void withTheWholeChainsStructure_theOpenLoopSolvesOnTheModel_toWithinAMicrometre() {
        ChainTask task = TestChains.task("offset7");
        KinematicChain chain = task.chain();
        Reacher chained = Reacher.builder(chain.joints(), 3).jacobians(Reacher.JacobianSource.CHAIN)
                .limits(chain.jointLimits()).build();
        Reacher local = Reacher.builder(chain.joints(), 3).jacobians(Reacher.JacobianSource.SAMPLES)
                .limits(chain.jointLimits()).build();
        VectorSource postures = task.exploration(new SeededRandom(20));
        for (int i = 0; i < 1000; i++) {
            double[] q = postures.next();
            chained.learn(q, chain.position(q));
            local.learn(q, chain.position(q));
        }
        VectorSource goals = task.goals(new SeededRandom(21));
        int solved = 0;
        int solvedLocally = 0;
        for (int g = 0; g < 20; g++) {
            double[] goal = goals.next();
            double[] q = chained.openLoop().solve(goal);
            assertTrue(chain.jointLimits().contains(q), "within the limits");
            solved += Vectors.distance(goal, chain.position(q)) < 1e-6 ? 1 : 0;
            solvedLocally += Vectors.distance(goal, chain.position(local.openLoop().solve(goal))) < 1e-6 ? 1 : 0;
        }
        assertTrue(solved >= 18, solved + " of 20 goals within a micrometre");
        assertEquals(0, solvedLocally, "one step on a local fit does not get there");
    }

    @Test
    void theWholeChainsStructure_dependsOnTheStoredSituationsOnly_andIsRefittedAsTheyGrow() {
        ChainTask task = TestChains.task("offset7");
        SampleStore a = stored(task, 200, 13);
        SampleStore b = stored(task, 200, 13);
        ChainJacobian asked = new ChainJacobian(a, FitSettings.SAMPLES_DEFAULT);
        VectorSource queries = task.exploration(new SeededRandom(14));
        for (int t = 0; t < 5; t++) {
            asked.at(queries.next());
        }
        VectorSource more = task.exploration(new SeededRandom(15));
        for (int i = 0; i < 100; i++) {
            double[] q = more.next();
            a.learn(q, task.chain().position(q));
            b.learn(q, task.chain().position(q));
        }
        double[] q = queries.next();
        LocalJacobian later = asked.at(q);
        assertEquals(new ChainJacobian(b, FitSettings.SAMPLES_DEFAULT).at(q), later);
        assertEquals(0, later.support());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> asked.at(new double[3]));
        assertEquals("posture must hold 7 values, got 3", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> asked.position(new double[] {0, 0, 0, 0, 0, 0, Double.NaN}));
        assertEquals(later, asked.at(q), "a refused posture changes nothing");
    }

    @Test
    void withASlidingJoint_theStructureSlidesThere_andTheClosedLoopKeepsWithinTheLimits() {
        ChainTask task = TestChains.task("slider5");
        KinematicChain chain = task.chain();
        Reacher reacher = Reacher.builder(chain.joints(), 3).jacobians(Reacher.JacobianSource.CHAIN)
                .limits(chain.jointLimits()).reach(ReachSettings.builder().damping(0.1).attempts(6).build()).build();
        VectorSource postures = task.exploration(new SeededRandom(5));
        for (int i = 0; i < 800; i++) {
            double[] q = postures.next();
            reacher.learn(q, chain.position(q));
        }
        ChainJacobian structured = new ChainJacobian(stored(task, 800, 5), FitSettings.SAMPLES_DEFAULT);
        for (int t = 0; t < 10; t++) {
            double[] q = postures.next();
            LocalJacobian j = structured.at(q);
            assertEquals(0, j.support(), "the structure with its third joint sliding explains the situations");
            double e = relative(j.matrix(), chain.jacobian(q));
            assertTrue(e < 1e-5, "relative error " + e + " at posture " + t);
        }
        boolean[] inside = {true};
        ClosedLoop loop = reacher.closedLoop(q -> {
            inside[0] &= chain.jointLimits().contains(q);
            return chain.position(q);
        }, new ReachableShell(3, 0, chain.totalLength()));
        VectorSource goals = task.goals(new SeededRandom(6));
        double start = 0;
        double last = 0;
        for (int g = 0; g < 10; g++) {
            ReachResult r = loop.reach(goals.next());
            start += r.startError();
            last += r.errors()[r.errors().length - 1];
        }
        assertTrue(inside[0], "every executed posture within the limits");
        assertTrue(last < 0.2 * start, "the closed loop gets nearer: " + last + " of " + start);
    }

    @Test
    void sameData_sameAnswer_andOtherThanThreeCoordinates_refused() {
        ChainTask task = TestChains.task("offset7");
        SampleStore a = stored(task, 500, 8);
        SampleStore b = stored(task, 500, 8);
        double[] q = task.exploration(new SeededRandom(9)).next();
        LocalJacobian first = new ChainJacobian(a, FitSettings.SAMPLES_DEFAULT).at(q);
        assertEquals(first, new ChainJacobian(b, FitSettings.SAMPLES_DEFAULT).at(q));
        assertArrayEquals(first.matrix()[0], new ChainJacobian(a, FitSettings.SAMPLES_DEFAULT).at(q).matrix()[0]);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> Reacher.builder(4, 2).jacobians(Reacher.JacobianSource.CHAIN));
        assertTrue(e.getMessage().contains("3 task coordinates"), e.getMessage());
    }

    private static SampleStore stored(ChainTask task, int count, long seed) {
        SampleStore store = new SampleStore(task.chain().joints(), 3);
        VectorSource postures = task.exploration(new SeededRandom(seed));
        for (int i = 0; i < count; i++) {
            double[] q = postures.next();
            store.learn(q, task.chain().position(q));
        }
        return store;
    }

    private static double relative(double[][] a, double[][] exact) {
        double e = 0;
        double t = 0;
        for (int i = 0; i < exact.length; i++) {
            for (int j = 0; j < exact[i].length; j++) {
                e += (a[i][j] - exact[i][j]) * (a[i][j] - exact[i][j]);
                t += exact[i][j] * exact[i][j];
            }
        }
        return Math.sqrt(e / t);
    }
}

package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.chain.ChainTask;
import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * The searches of the nearest situations and contexts (the task space's k-d tree, the postures'
 * columns) answer bit for bit what a linear scan in order answers: the same rows, distances and
 * ranking, ties to the lower row, on coarse grids of values (many ties, duplicates), on angles at
 * and next to ±π, as rows are appended and removed; and a reacher gives the same answers either way.
 */
class NearestSearchTest {

    @Test
    void postureColumns_answerAsTheScan_withTiesSeamsAndRemovals() {
        Random random = new Random(5);
        for (int n : new int[] {1, 2, 3, 7, 9}) {
            for (int trial = 0; trial < 6; trial++) {
                int size = 1 + random.nextInt(400);
                double[] flat = new double[size * n];
                PostureColumns columns = new PostureColumns(n);
                for (int i = 0; i < size; i++) {
                    for (int j = 0; j < n; j++) {
                        flat[i * n + j] = angle(random, trial);
                    }
                    columns.append(flat, i * n);
                }
                for (int q = 0; q < 30; q++) {
                    int removed = random.nextInt(size);
                    if (size > 1 && q % 5 == 4) {
                        columns.remove(removed);
                        System.arraycopy(flat, (removed + 1) * n, flat, removed * n, (size - removed - 1) * n);
                        size--;
                    }
                    double[] query = new double[n];
                    for (int j = 0; j < n; j++) {
                        query[j] = q % 3 == 0 ? flat[random.nextInt(size) * n + j] : angle(random, trial);
                    }
                    int k = 1 + random.nextInt(Math.min(size, 70));
                    NearestSelection expected = new NearestSelection(k);
                    expected.reset(k);
                    for (int i = 0; i < size; i++) {
                        double bound = expected.bound();
                        double s = JointSpace.distanceSquared(flat, i, query, bound);
                        if (s < bound) {
                            expected.offer(s, i);
                        }
                    }
                    NearestSelection actual = new NearestSelection(k);
                    actual.reset(k);
                    columns.nearest(query, actual);
                    assertSame(expected, actual, n + " joints, trial " + trial + ", query " + q);
                }
            }
        }
    }

    @Test
    void kdIndex_answersAsTheScan_asRowsAreAppended() {
        Random random = new Random(6);
        for (int m : new int[] {1, 2, 3, 5}) {
            double[] flat = new double[2000 * m];
            KdIndex index = new KdIndex(m);
            int size = 0;
            boolean rebuilt = false;
            while (size < 2000) {
                int add = 1 + random.nextInt(150);
                for (int a = 0; a < add && size < 2000; a++, size++) {
                    for (int c = 0; c < m; c++) {
                        flat[size * m + c] = m == 5 ? random.nextGaussian() * 3 : random.nextInt(7) * 0.25 - 0.5;
                    }
                }
                for (int q = 0; q < 10; q++) {
                    double[] point = new double[m];
                    for (int c = 0; c < m; c++) {
                        point[c] = q % 2 == 0 ? flat[random.nextInt(size) * m + c] : random.nextGaussian();
                    }
                    int k = 1 + random.nextInt(Math.min(size, 20));
                    NearestSelection expected = new NearestSelection(k);
                    expected.reset(k);
                    for (int i = 0; i < size; i++) {
                        double s = 0;
                        for (int c = 0; c < m; c++) {
                            double d = flat[i * m + c] - point[c];
                            s += d * d;
                        }
                        if (s < expected.bound()) {
                            expected.offer(s, i);
                        }
                    }
                    NearestSelection actual = new NearestSelection(k);
                    actual.reset(k);
                    index.nearest(flat, size, point, actual);
                    assertSame(expected, actual, m + " coordinates, " + size + " rows, query " + q);
                }
                rebuilt |= index.indexed() > KdIndex.TAIL;
            }
            assertTrue(rebuilt, "the tree was built");
        }
    }

    @Test
    void reacher_answersTheSame_withIndexesAndWithScans() {
        ChainTask task = TestChains.task("offset7");
        for (Reacher.JacobianSource source : Reacher.JacobianSource.values()) {
            Reacher[] reachers = new Reacher[2];
            for (int r = 0; r < 2; r++) {
                reachers[r] = Reacher.builder(7, 3).jacobians(source).limits(task.chain().jointLimits())
                        .reach(ReachSettings.builder().damping(0.1).attempts(4).build()).build();
                reachers[r].useIndex(r == 0);
                VectorSource postures = task.exploration(new SeededRandom(3));
                for (int i = 0; i < 400; i++) {
                    double[] q = postures.next();
                    reachers[r].learn(q, task.chain().position(q));
                }
            }
            VectorSource goals = task.goals(new SeededRandom(4));
            ReachableShell shell = new ReachableShell(3, 0, task.chain().totalLength());
            ClosedLoop[] loops = new ClosedLoop[2];
            for (int r = 0; r < 2; r++) {
                loops[r] = reachers[r].closedLoop(q -> task.chain().position(q), shell);
            }
            for (int g = 0; g < 12; g++) {
                double[] goal = goals.next();
                assertArrayEquals(reachers[1].openLoop().solve(goal), reachers[0].openLoop().solve(goal), source + " open loop");
                ReachResult scanned = loops[1].reach(goal);
                ReachResult indexed = loops[0].reach(goal);
                assertArrayEquals(scanned.errors(), indexed.errors(), source + " closed loop, goal " + g);
                assertArrayEquals(scanned.posture(), indexed.posture(), source + " closed loop, goal " + g);
            }
            assertEquals(reachers[1].situations(), reachers[0].situations());
        }
    }

    /** An angle of [−π, π): on a coarse grid (ties), at or next to ±π, or anywhere. */
    private static double angle(Random random, int trial) {
        switch (trial % 3) {
            case 0:
                return -Math.PI + random.nextInt(8) * Math.PI / 4;
            case 1:
                double[] seam = {-Math.PI, Math.nextUp(-Math.PI), Math.nextDown(Math.PI), 0, Math.nextDown(0.0),
                    Math.PI / 2, -Math.PI / 2};
                return random.nextInt(4) == 0 ? seam[random.nextInt(seam.length)] : (random.nextDouble() * 2 - 1) * Math.PI;
            default:
                return (random.nextDouble() * 2 - 1) * Math.PI;
        }
    }

    private static void assertSame(NearestSelection expected, NearestSelection actual, String where) {
        assertEquals(expected.size(), actual.size(), where);
        for (int r = 0; r < expected.size(); r++) {
            assertEquals(expected.index(r), actual.index(r), where + ", rank " + r);
            assertEquals(Double.doubleToRawLongBits(expected.distance(r)), Double.doubleToRawLongBits(actual.distance(r)),
                    where + ", rank " + r);
        }
    }
}

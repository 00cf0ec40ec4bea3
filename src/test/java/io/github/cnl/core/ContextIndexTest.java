package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.model.LocalModel;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;

/** The index finds exactly the contexts a scan of the population finds, whatever happens to them. */
class ContextIndexTest {

    private static List<Long> ids(List<ContextAgent> list) {
        return list.stream().map(ContextAgent::id).toList();
    }

    private static List<Long> scan(List<ContextAgent> all, double[] lo, double[] hi) {
        List<Long> ids = new ArrayList<>();
        for (ContextAgent c : all) {
            if (!c.isDestroyed() && c.box().intersects(lo, hi)) {
                ids.add(c.id());
            }
        }
        return ids;
    }

    @Property(tries = 60, seed = "7")
    void query_findsWhatAScanFinds(@ForAll @IntRange(min = 1, max = 9) int n,
            @ForAll @IntRange(min = 0, max = 400) int population, @ForAll long seed,
            @ForAll @IntRange(min = 0, max = 2) int offsetKind) {
        SeededRandom random = new SeededRandom(seed);
        // data near 0, or offset by 10^6 with the origin at the data or left at 0 (far from the data)
        double offset = offsetKind == 0 ? 0 : 1e6;
        double[] origin = new double[n];
        Arrays.fill(origin, offsetKind == 1 ? offset : 0);
        ContextLearner owner = new ContextLearner(LearnerConfig.builder().perceptions(n).build());
        double[] maxLength = new double[n];
        double[] span = new double[n];
        for (int i = 0; i < n; i++) {
            span[i] = 1 + 99 * random.nextDouble();
            maxLength[i] = span[i] * 0.06;
        }
        ContextIndex index = new ContextIndex(n);
        List<ContextAgent> all = new ArrayList<>();
        for (int k = 0; k < population; k++) {
            double[] centre = new double[n];
            double[] half = new double[n];
            for (int i = 0; i < n; i++) {
                // crowded and spread perceptions alike, and now and then a box much larger than a cell
                double spread = i % 3 == 0 ? 0.1 : 1;
                centre[i] = offset + span[i] * spread * random.nextGaussian();
                half[i] = maxLength[i] * (random.nextDouble() < 0.02 ? 40 : random.nextDouble()) / 2 + 1e-9;
            }
            all.add(new ContextAgent(owner, ValidityBox.centred(centre, half), LocalModel.constant(n, new double[] {0})));
        }
        index.rebuild(all.subList(0, population / 2), maxLength, span, origin);
        for (ContextAgent c : all.subList(population / 2, population)) {
            index.add(c);
        }
        for (int step = 0; step < 60; step++) {
            ContextAgent c = population == 0 ? null : all.get(random.nextInt(population));
            double roll = random.nextDouble();
            if (c != null && roll < 0.3) {
                // a border moves, inwards or outwards
                int i = random.nextInt(n);
                double length = c.box().length(i);
                if (random.nextBoolean()) {
                    c.box().setEnd(i, c.box().start(i) + length * (0.2 + 1.5 * random.nextDouble()));
                } else {
                    c.box().setStart(i, c.box().end(i) - length * (0.2 + 1.5 * random.nextDouble()));
                }
                index.moved(c);
            } else if (c != null && roll < 0.4 && all.contains(c)) {
                index.remove(c);
                all.remove(c);
                population--;
            } else if (roll < 0.45) {
                index.rebuild(all, maxLength, span, origin);
            }
            double[] lo = new double[n];
            double[] hi = new double[n];
            for (int i = 0; i < n; i++) {
                double centre = offset + span[i] * random.nextGaussian() * (i % 3 == 0 ? 0.1 : 1);
                double radius = maxLength[i] * (random.nextDouble() < 0.3 ? 0 : 10 * random.nextDouble());
                boolean unbounded = random.nextDouble() < 0.2;
                lo[i] = unbounded ? Double.NEGATIVE_INFINITY : centre - radius;
                hi[i] = unbounded ? Double.POSITIVE_INFINITY : centre + radius;
            }
            List<ContextAgent> found = new ArrayList<>();
            index.query(lo, hi, found);
            assertEquals(scan(all, lo, hi), ids(found), "query " + Arrays.toString(lo) + " " + Arrays.toString(hi));
            List<ContextAgent> anyOrder = new ArrayList<>();
            index.queryInAnyOrder(lo, hi, anyOrder);
            assertEquals(scan(all, lo, hi), ids(anyOrder).stream().sorted().toList(), "the same contexts in any order");
        }
    }

    private static int occupiedCellsAfter(double offset, int cycles) {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(2).precisionRange(0.03)
                .errorMargin(0.01).seed(17).build());
        SeededRandom random = new SeededRandom(99);
        for (int t = 0; t < cycles; t++) {
            double a = random.nextDouble();
            double b = random.nextDouble();
            learner.learn(new double[] {offset + a, offset + b}, Math.sin(5 * a) + b * b);
        }
        return learner.index().occupiedCells();
    }

    @Test
    void dataFarFromZero_spreadOverAsManyCellsAsDataNearZero() {
        int near = occupiedCellsAfter(0, 3000);
        assertTrue(near > 100, near + " cells near 0");
        for (double offset : new double[] {1e6, -1e6, 1e12}) {
            int far = occupiedCellsAfter(offset, 3000);
            assertTrue(far > near / 2, far + " cells at offset " + offset + " against " + near + " near 0");
        }
    }
}

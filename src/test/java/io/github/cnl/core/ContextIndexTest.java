package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.cnl.core.model.MillerLocalModel;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;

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
            @ForAll @IntRange(min = 0, max = 400) int population, @ForAll long seed) {
        SeededRandom random = new SeededRandom(seed);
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
                centre[i] = span[i] * spread * random.nextGaussian();
                half[i] = maxLength[i] * (random.nextDouble() < 0.02 ? 40 : random.nextDouble()) / 2 + 1e-9;
            }
            all.add(new ContextAgent(owner, ValidityBox.centred(centre, half), MillerLocalModel.constant(n, 0)));
        }
        index.rebuild(all.subList(0, population / 2), maxLength, span);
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
                index.rebuild(all, maxLength, span);
            }
            double[] lo = new double[n];
            double[] hi = new double[n];
            for (int i = 0; i < n; i++) {
                double centre = span[i] * random.nextGaussian() * (i % 3 == 0 ? 0.1 : 1);
                double radius = maxLength[i] * (random.nextDouble() < 0.3 ? 0 : 10 * random.nextDouble());
                boolean unbounded = random.nextDouble() < 0.2;
                lo[i] = unbounded ? Double.NEGATIVE_INFINITY : centre - radius;
                hi[i] = unbounded ? Double.POSITIVE_INFINITY : centre + radius;
            }
            List<ContextAgent> found = new ArrayList<>();
            index.query(lo, hi, found);
            assertEquals(scan(all, lo, hi), ids(found), "query " + Arrays.toString(lo) + " " + Arrays.toString(hi));
        }
    }
}

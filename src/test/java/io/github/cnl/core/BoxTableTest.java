package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.cnl.core.model.LocalModel;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;

/** The table finds, in id order, what a scan of the live boxes finds, through removals, holes and compactions. */
class BoxTableTest {

    @Property(tries = 40, seed = "11")
    void collect_findsWhatAScanOfTheBoxesFinds(@ForAll @IntRange(min = 1, max = 7) int n,
            @ForAll @IntRange(min = 0, max = 300) int population, @ForAll long seed) {
        SeededRandom random = new SeededRandom(seed);
        ContextLearner owner = new ContextLearner(LearnerConfig.builder().perceptions(n).build());
        List<ContextAgent> all = new ArrayList<>();
        BoxTable table = new BoxTable(n);
        for (int k = 0; k < population; k++) {
            double[] centre = new double[n];
            double[] half = new double[n];
            for (int i = 0; i < n; i++) {
                centre[i] = random.nextDouble();
                half[i] = 0.2 * random.nextDouble() + 1e-9;
            }
            all.add(new ContextAgent(owner, ValidityBox.centred(centre, half), LocalModel.constant(n, new double[] {0})));
        }
        // added out of id order, then in order
        List<ContextAgent> shuffled = new ArrayList<>(all.subList(0, population / 3));
        for (int k = shuffled.size() - 1; k > 0; k--) {
            int j = random.nextInt(k + 1);
            shuffled.set(j, shuffled.set(k, shuffled.get(j)));
        }
        shuffled.forEach(table::add);
        all.subList(population / 3, population).forEach(table::add);
        List<ContextAgent> live = new ArrayList<>(all);
        for (int step = 0; step < 200; step++) {
            double roll = random.nextDouble();
            if (!live.isEmpty() && roll < 0.4) {
                ContextAgent c = live.remove(random.nextInt(live.size()));
                table.remove(c);
            } else if (!live.isEmpty() && roll < 0.7) {
                ContextAgent c = live.get(random.nextInt(live.size()));
                int i = random.nextInt(n);
                c.box().setEnd(i, c.box().start(i) + c.box().length(i) * (0.2 + 1.5 * random.nextDouble()));
                table.moved(c);
            } else if (!live.isEmpty() && roll < 0.75) {
                live.get(random.nextInt(live.size())).markDestroyed();
            }
            double[] lo = new double[n];
            double[] hi = new double[n];
            for (int i = 0; i < n; i++) {
                double centre = random.nextDouble();
                double radius = random.nextDouble() < 0.1 ? Double.POSITIVE_INFINITY : 0.5 * random.nextDouble();
                lo[i] = centre - radius;
                hi[i] = centre + radius;
            }
            List<Long> expected = new ArrayList<>();
            for (ContextAgent c : live) {
                if (!c.isDestroyed() && c.box().intersects(lo, hi)) {
                    expected.add(c.id());
                }
            }
            List<ContextAgent> found = new ArrayList<>();
            table.collect(lo, hi, found);
            assertEquals(expected, found.stream().map(ContextAgent::id).toList(),
                    "step " + step + " " + Arrays.toString(lo) + " " + Arrays.toString(hi));
            assertEquals(live.size(), table.size(), "contexts held");
        }
    }
}

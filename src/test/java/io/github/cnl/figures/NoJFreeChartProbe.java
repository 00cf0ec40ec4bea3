package io.github.cnl.figures;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Function;

/**
 * Run by {@link MissingJFreeChartTest} in a class loader without JFreeChart: calls every entry point
 * of the package that draws, and returns what each threw.
 */
public final class NoJFreeChartProbe implements Function<Path, List<String>> {

    /** For reflection. */
    public NoJFreeChartProbe() {
    }

    @Override
    public List<String> apply(Path dir) {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(2).seed(1).build());
        learner.learn(new double[] {1, 2}, 3);
        List<String> outcomes = new ArrayList<>();
        outcomes.add(outcome(() -> ContextProjectionFigure.write(learner.snapshot(), 0, 1, dir.resolve("a.png"))));
        outcomes.add(outcome(() -> ContextProjectionFigure.write(learner.snapshot(), 0, 1, dir.resolve("b.png"),
                "title", "x", "y")));
        outcomes.add(outcome(() -> SweepFigure.builder("neighborhood", "joints")));
        outcomes.add(outcome(() -> ArmFigure.builder(50)));
        outcomes.add(outcome(() -> PaperFigures.writeAll(dir, dir.resolve("figures"))));
        outcomes.add(outcome(() -> ComparisonFigure.write(dir.resolve("compare.csv"), dir.resolve("c.png"))));
        outcomes.add(outcome(() -> ComparisonFigures.writeAll(dir.resolve("compare.csv"), dir.resolve("figures"))));
        return outcomes;
    }

    private interface Call {
        void run() throws Exception;
    }

    private static String outcome(Call call) {
        try {
            call.run();
            return "returned";
        } catch (Exception e) {
            return e.getClass().getName() + ": " + e.getMessage();
        } catch (LinkageError e) {
            return e.getClass().getName() + ": " + e.getMessage();
        }
    }
}

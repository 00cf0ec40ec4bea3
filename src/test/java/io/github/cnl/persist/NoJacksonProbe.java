package io.github.cnl.persist;

import io.github.cnl.tasks.arm.ArmModel;
import io.github.cnl.tasks.arm.ArmModelFile;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Function;

/**
 * Run by {@link MissingJacksonTest} in a class loader without jackson-core: calls every entry point
 * of the package and returns what each threw.
 */
public final class NoJacksonProbe implements Function<Path, List<String>> {

    /** For reflection. */
    public NoJacksonProbe() {
    }

    @Override
    public List<String> apply(Path dir) {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(3).seed(1).build());
        learner.learn(new double[] {1, 2, 3}, 4);
        List<String> outcomes = new ArrayList<>();
        outcomes.add(outcome(() -> LearnerFile.write(learner.exportState(), dir.resolve("a.json"))));
        outcomes.add(outcome(() -> LearnerFile.read(dir.resolve("a.json"))));
        outcomes.add(outcome(() -> LearnerFile.read(dir.resolve("a.json"), 3)));
        outcomes.add(outcome(() -> ArmModelFile.write(dir.resolve("b.json"),
                new ArmModel(learner, io.github.cnl.tasks.arm.ArmTask.planar(2)))));
        outcomes.add(outcome(() -> ArmModelFile.read(dir.resolve("b.json"))));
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
        }
    }
}

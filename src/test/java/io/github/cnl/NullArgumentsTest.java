package io.github.cnl;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.ContextSnapshot;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerListener;
import io.github.cnl.core.LearnerState;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.core.PerceptionRanges;
import io.github.cnl.core.PredictionError;
import io.github.cnl.core.model.UpdateWeighting;
import io.github.cnl.persist.LearnerFile;
import io.github.cnl.tasks.LearningTask;
import io.github.cnl.tasks.TaskDescription;
import io.github.cnl.tasks.TaskFactory;
import io.github.cnl.tasks.arm.ArmModel;
import io.github.cnl.tasks.arm.ArmModelFile;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.catalog.TaskCatalog;
import java.lang.reflect.Constructor;
import java.lang.reflect.Executable;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.UnaryOperator;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Every public constructor and method of the learner, its configuration and its files refuses a null
 * argument with an {@link IllegalArgumentException} naming it, as it refuses any other bad argument,
 * never with a {@link NullPointerException}.
 */
class NullArgumentsTest {

    @TempDir
    Path dir;

    private final ContextLearner learner = learnt();

    private static ContextLearner learnt() {
        ContextLearner l = new ContextLearner(LearnerConfig.builder().perceptions(2).seed(1).build());
        l.learn(new double[] {0.1, 0.2}, 1);
        return l;
    }

    /** A valid value of each parameter type these types take, or null if there is none. */
    private Object sample(Class<?> type) {
        Map<Class<?>, Object> samples = Map.ofEntries(
                Map.entry(double[].class, new double[] {0.1, 0.2}),
                Map.entry(int[].class, new int[] {0}),
                Map.entry(long[].class, learner.exportState().randomState()),
                Map.entry(double[][].class, new double[][] {{0.1, 0.2}}),
                Map.entry(String.class, "x"),
                Map.entry(Path.class, dir.resolve("f.json")),
                Map.entry(LearnerConfig.class, learner.config()),
                Map.entry(LearnerState.class, learner.exportState()),
                Map.entry(ContextLearner.class, learner),
                Map.entry(LearnerListener.class, new LearnerListener() {
                }),
                Map.entry(PredictionError.class, PredictionError.ABSOLUTE),
                Map.entry(UpdateWeighting.class, UpdateWeighting.ARTIFICIAL_SITUATIONS),
                Map.entry(PerceptionRanges.class, new PerceptionRanges(new double[] {0, 0}, new double[] {1, 1})),
                Map.entry(UnaryOperator.class, UnaryOperator.identity()),
                Map.entry(Map.class, Map.of()),
                Map.entry(List.class, List.of()),
                Map.entry(LearnerStatistics.class, learner.statistics()),
                Map.entry(LearnerFile.Contents.class, LearnerFile.Contents.of(learner.exportState())),
                Map.entry(TaskDescription.class, ArmTask.planar(2).description()),
                Map.entry(TaskFactory.class, (TaskFactory) d -> (LearningTask) ArmTask.planar(2)),
                Map.entry(ArmModel.class, new ArmModel(new ContextLearner(LearnerConfig.builder().perceptions(3)
                        .build()), ArmTask.planar(2))),
                Map.entry(ContextSnapshot.class, learner.snapshot().contexts().get(0)));
        return samples.get(type);
    }

    private List<String> npes(Class<?> type, Object instance) {
        List<String> found = new ArrayList<>();
        List<Executable> members = new ArrayList<>(List.of(type.getConstructors()));
        for (Method m : type.getMethods()) {
            if (m.getDeclaringClass() == type && (instance != null || Modifier.isStatic(m.getModifiers()))) {
                members.add(m);
            }
        }
        for (Executable e : members) {
            Class<?>[] params = e.getParameterTypes();
            for (int i = 0; i < params.length; i++) {
                if (params[i].isPrimitive() || documentedNull(e, i)) {
                    continue;
                }
                Object[] args = arguments(params, i);
                if (args == null) {
                    continue;
                }
                Throwable thrown = invoke(e, instance, args);
                boolean answersFalse = e.getName().equals("equals") || e.getName().equals("removeListener");
                if (!(thrown instanceof IllegalArgumentException) && !(answersFalse && thrown == null)) {
                    found.add(type.getSimpleName() + "." + e.getName() + " with null argument " + i + " threw "
                            + thrown);
                }
            }
        }
        return found;
    }

    /**
     * The null arguments the javadoc allows: the learner of a learner file's contents of a kind other
     * than "learner" (a composite holding its learners by name only; the sample kind is "x").
     */
    private static boolean documentedNull(Executable e, int i) {
        return e instanceof Constructor<?> && e.getDeclaringClass() == LearnerFile.Contents.class
                && e.getParameterCount() == 6 && i == 1;
    }

    private Object[] arguments(Class<?>[] params, int nullAt) {
        Object[] args = new Object[params.length];
        for (int j = 0; j < params.length; j++) {
            if (j == nullAt) {
                continue;
            }
            if (params[j].isPrimitive()) {
                args[j] = params[j] == double.class ? 0.5 : params[j] == long.class ? 1L
                        : params[j] == boolean.class ? false : (Object) 1;
            } else {
                args[j] = sample(params[j]);
                if (args[j] == null) {
                    return null;
                }
            }
        }
        return args;
    }

    private static Throwable invoke(Executable e, Object instance, Object[] args) {
        try {
            if (e instanceof Constructor<?> c) {
                c.newInstance(args);
            } else {
                ((Method) e).invoke(instance, args);
            }
            return null;
        } catch (InvocationTargetException t) {
            return t.getCause();
        } catch (ReflectiveOperationException | IllegalArgumentException t) {
            return t;
        }
    }

    @Test
    void everyEntryOfTheLearnerAndItsFiles_refusesNullWithIllegalArgument() {
        List<String> found = new ArrayList<>();
        found.addAll(npes(ContextLearner.class, learner));
        found.addAll(npes(LearnerConfig.class, learner.config()));
        found.addAll(npes(LearnerConfig.Builder.class, LearnerConfig.builder()));
        found.addAll(npes(PerceptionRanges.class, null));
        found.addAll(npes(LearnerState.class, null));
        found.addAll(npes(io.github.cnl.core.Exploitation.class, null));
        found.addAll(npes(io.github.cnl.core.Neighbor.class, null));
        found.addAll(npes(io.github.cnl.core.ContextState.class, null));
        found.addAll(npes(LearnerFile.class, null));
        found.addAll(npes(LearnerFile.Contents.class, null));
        found.addAll(npes(LearnerFile.Table.class, null));
        found.addAll(npes(TaskCatalog.class, TaskCatalog.standard()));
        found.addAll(npes(ArmModelFile.class, null));
        assertEquals(List.of(), found);
    }
}

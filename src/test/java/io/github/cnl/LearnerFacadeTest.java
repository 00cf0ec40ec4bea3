package io.github.cnl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.amas.Agent;
import io.github.cnl.amas.Amas;
import io.github.cnl.amas.Environment;
import io.github.cnl.core.ContextLearner;
import java.lang.reflect.GenericArrayType;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.lang.reflect.ParameterizedType;
import java.lang.reflect.Type;
import java.lang.reflect.TypeVariable;
import java.lang.reflect.WildcardType;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import java.util.random.RandomGenerator;
import org.junit.jupiter.api.Test;

/**
 * The learner is a facade: a user, outside its package, can neither run a cycle nor add an agent nor
 * reach the AMAS, its environment or its random generator through any public method.
 */
class LearnerFacadeTest {

    private static final Set<String> KERNEL_CALLS = Set.of("cycle", "cycles", "addAgent", "environment", "random",
            "agentCount", "executionPolicy", "agents", "applyPendingChanges", "restoreCounters", "nextAgentId");

    @Test
    void learner_isNoAmas_andIsFinal() {
        assertFalse(Amas.class.isAssignableFrom(ContextLearner.class), "ContextLearner must not be an Amas");
        assertEquals(Object.class, ContextLearner.class.getSuperclass());
        assertTrue(Modifier.isFinal(ContextLearner.class.getModifiers()));
    }

    @Test
    void learner_exposesNoKernelCall() {
        List<String> exposed = new ArrayList<>();
        for (Method m : ContextLearner.class.getMethods()) {
            if (KERNEL_CALLS.contains(m.getName())) {
                exposed.add(m.toString());
            }
        }
        for (Method m : ContextLearner.class.getDeclaredMethods()) {
            if (Modifier.isProtected(m.getModifiers())) {
                exposed.add(m.toString());
            }
        }
        assertEquals(List.of(), exposed);
    }

    /**
     * Follows every public method of every public type a user can obtain from the learner (return
     * types and their type arguments): none is a generator, an AMAS, an agent or an environment.
     */
    @Test
    void noPublicPath_leadsFromTheLearnerToItsGeneratorOrItsAgents() {
        Set<Class<?>> seen = new HashSet<>();
        Deque<Class<?>> todo = new ArrayDeque<>(List.of(ContextLearner.class));
        List<String> leaks = new ArrayList<>();
        while (!todo.isEmpty()) {
            Class<?> type = todo.pop();
            if (!seen.add(type) || !type.getName().startsWith("io.github.cnl.")) {
                continue;
            }
            for (Method m : type.getMethods()) {
                if (m.getDeclaringClass() == Object.class || m.isSynthetic()) {
                    continue;
                }
                List<Class<?>> returned = new ArrayList<>();
                collect(m.getGenericReturnType(), returned, new HashSet<>());
                for (Class<?> r : returned) {
                    if (RandomGenerator.class.isAssignableFrom(r) || Random.class.isAssignableFrom(r)
                            || Amas.class.isAssignableFrom(r) || Agent.class.isAssignableFrom(r)
                            || Environment.class.isAssignableFrom(r)) {
                        leaks.add(type.getSimpleName() + "." + m.getName() + " -> " + r.getName());
                    }
                    todo.push(r);
                }
            }
        }
        assertEquals(List.of(), leaks);
        assertTrue(seen.size() > 3, "the walk must reach the learner's value types, it reached " + seen);
    }

    private static void collect(Type t, List<Class<?>> out, Set<Type> visited) {
        if (!visited.add(t)) {
            return;
        }
        if (t instanceof Class<?> c) {
            out.add(c.isArray() ? c.getComponentType() : c);
        } else if (t instanceof ParameterizedType p) {
            collect(p.getRawType(), out, visited);
            for (Type a : p.getActualTypeArguments()) {
                collect(a, out, visited);
            }
        } else if (t instanceof GenericArrayType g) {
            collect(g.getGenericComponentType(), out, visited);
        } else if (t instanceof TypeVariable<?> v) {
            for (Type b : v.getBounds()) {
                collect(b, out, visited);
            }
        } else if (t instanceof WildcardType w) {
            for (Type u : w.getUpperBounds()) {
                collect(u, out, visited);
            }
        }
    }
}

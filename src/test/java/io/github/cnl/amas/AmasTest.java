package io.github.cnl.amas;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class AmasTest {

    static final class Log extends Environment {
        final List<String> events = new ArrayList<>();

        Log() {
            super(new SeededRandom(1));
        }
    }

    static final class Toy extends Amas<Toy, Log> {
        Toy(ExecutionPolicy policy) {
            super(new Log(), policy);
        }

        @Override
        protected void onSystemCycleBegin() {
            environment().events.add("begin");
        }

        @Override
        protected void onSystemCycleEnd() {
            environment().events.add("end");
        }
    }

    static class Probe extends Agent<Toy, Log> {
        Probe(Toy amas) {
            super(amas);
        }

        void log(String what) {
            environment().events.add(what + id());
        }

        @Override
        protected void onPerceive() {
            log("perceive");
        }

        @Override
        protected void onAct() {
            log("act");
        }

        @Override
        protected void onReady() {
            log("ready");
        }

        @Override
        protected void onDestroy() {
            log("destroyed");
        }

        @Override
        protected double computeCriticality() {
            return id() + 0.5;
        }
    }

    @Test
    void twoPhases_everyAgentPerceivesBeforeAnyActs() {
        Toy toy = new Toy(ExecutionPolicy.TWO_PHASES);
        toy.addAgent(new Probe(toy));
        toy.addAgent(new Probe(toy));
        toy.cycle();
        toy.environment().events.clear();
        toy.cycle();
        assertEquals(List.of("begin", "perceive0", "perceive1", "act0", "act1", "end"), toy.environment().events);
    }

    @Test
    void onePhase_eachAgentActsBeforeTheNextPerceives() {
        Toy toy = new Toy(ExecutionPolicy.ONE_PHASE);
        toy.addAgent(new Probe(toy));
        toy.addAgent(new Probe(toy));
        toy.cycle();
        toy.environment().events.clear();
        toy.cycle();
        assertEquals(List.of("begin", "perceive0", "act0", "perceive1", "act1", "end"), toy.environment().events);
    }

    @Test
    void creationDuringACycle_takesEffectAtItsEnd() {
        Toy toy = new Toy(ExecutionPolicy.TWO_PHASES);
        toy.addAgent(new Probe(toy) {
            @Override
            protected void onAct() {
                super.onAct();
                if (amas().cycles() == 1) {
                    amas().addAgent(new Probe(amas()));
                }
            }
        });
        toy.cycle();
        toy.cycle();
        assertEquals(2, toy.agentCount());
        List<String> e = toy.environment().events;
        assertEquals("ready1", e.get(e.size() - 1), "added after the cycle's end: " + e);
        assertEquals("end", e.get(e.size() - 2));
    }

    @Test
    void destructionDuringACycle_takesEffectAtItsEnd() {
        Toy toy = new Toy(ExecutionPolicy.TWO_PHASES);
        Probe doomed = new Probe(toy) {
            @Override
            protected void onAct() {
                super.onAct();
                destroy();
                destroy();
            }
        };
        toy.addAgent(doomed);
        toy.cycle();
        assertEquals(1, toy.agentCount(), "an agent added outside a cycle joins at the end of the next one");
        toy.environment().events.clear();
        toy.cycle();
        assertTrue(doomed.isDestroyed());
        assertEquals(0, toy.agentCount());
        assertEquals(List.of("begin", "perceive0", "act0", "end", "destroyed0"), toy.environment().events);
    }

    @Test
    void ids_areCountedPerSystem() {
        Toy a = new Toy(ExecutionPolicy.TWO_PHASES);
        Toy b = new Toy(ExecutionPolicy.TWO_PHASES);
        assertEquals(0, new Probe(a).id());
        assertEquals(1, new Probe(a).id());
        assertEquals(0, new Probe(b).id());
    }

    @Test
    void criticality_isComputedInTheCycle() {
        Toy toy = new Toy(ExecutionPolicy.TWO_PHASES);
        Probe p = new Probe(toy);
        toy.addAgent(p);
        toy.cycle();
        toy.cycle();
        assertEquals(0.5, p.criticality());
    }

    @Test
    void failingAgents_areGatheredIntoOneExceptionWithCauseAndSuppressed() {
        Toy toy = new Toy(ExecutionPolicy.TWO_PHASES);
        IllegalStateException first = new IllegalStateException("first");
        IllegalStateException second = new IllegalStateException("second");
        for (RuntimeException failure : List.of(first, second)) {
            toy.addAgent(new Probe(toy) {
                @Override
                protected void onAct() {
                    if (amas().cycles() > 0) {
                        throw failure;
                    }
                }
            });
        }
        toy.cycle();
        AgentFailureException e = assertThrows(AgentFailureException.class, toy::cycle);
        assertSame(first, e.getCause());
        assertSame(second, e.getSuppressed()[0]);
        assertTrue(e.getMessage().contains("2 agent(s) failed"), e.getMessage());
        assertTrue(e.getMessage().contains("first") && e.getMessage().contains("second"), e.getMessage());
    }

    @Test
    void addAgent_ofAnotherSystem_isRefused() {
        Toy a = new Toy(ExecutionPolicy.TWO_PHASES);
        Toy b = new Toy(ExecutionPolicy.TWO_PHASES);
        assertThrows(IllegalArgumentException.class, () -> a.addAgent(new Probe(b)));
    }
}

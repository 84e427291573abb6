// A Modbus TCP server from the npm package modbus-serial: an implementation independent of
// libmodbus for triaxcal's driver to talk to. Usage: node server.js PORT
// Prints "ready PORT" once listening; exits when its stdin closes (the test ended), on SIGTERM,
// or after a 60 s watchdog, so it never outlives the test.
"use strict";
const ModbusRTU = require("modbus-serial");

const port = Number(process.argv[2]);
const holding = new Uint16Array(100);
const input = Uint16Array.from({ length: 100 }, (_, i) => 1000 + i);
const coils = new Array(64).fill(false);

// Values laid out by Node's own IEEE-754 encoder, high word first, to check the client's
// word order against an independent encoder.
const word = Buffer.alloc(8);
word.writeFloatBE(-9.80665, 0);
word.writeInt32BE(-123456789, 4);
for (let i = 0; i < 4; ++i) holding[40 + i] = word.readUInt16BE(2 * i);

function check(address, size) {
    if (address < 0 || address >= size) throw { modbusErrorCode: 0x02, msg: "Illegal data address" };
}

const vector = {
    getHoldingRegister: (address) => { check(address, holding.length); return holding[address]; },
    getInputRegister: (address) => { check(address, input.length); return input[address]; },
    getCoil: (address) => { check(address, coils.length); return coils[address]; },
    setRegister: (address, value) => { check(address, holding.length); holding[address] = value; },
    setCoil: (address, value) => { check(address, coils.length); coils[address] = Boolean(value); },
};

const server = new ModbusRTU.ServerTCP(vector, { host: "127.0.0.1", port: port, unitID: 1 });
server.on("initialized", () => console.log("ready " + port));
server.on("serverError", (error) => {
    console.error("server error: " + error.message);
    process.exit(2);
});
server.on("socketError", () => {});
process.stdin.on("end", () => process.exit(0));
process.stdin.resume();
process.on("SIGTERM", () => process.exit(0));
setTimeout(() => {
    console.error("watchdog: exiting after 60 s");
    process.exit(3);
}, 60000).unref();

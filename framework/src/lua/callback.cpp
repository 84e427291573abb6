// C++ callbacks as Lua functions, arguments, values and userdata handles. The rule throughout:
// a Lua error (longjmp) is raised only from a frame that owns no C++ object, after every
// destructor has run; C++ exceptions never cross Lua's C frames.
#include <new>

#include "lua/runtime.hpp"

namespace triaxcal::lua {

namespace {

using object_ptr = std::shared_ptr<void>;

/// Runs the callback; returns the number of results pushed, or -1 with the error message
/// (located at the calling line, as luaL_error would) on top of the stack.
int invoke(lua_State* L, callback_entry& entry) noexcept {
    state::runtime& rt = owner(L).rt();
    host_section host(rt);
    const int base = lua_gettop(L);
    try {
        const std::vector<value> results = entry.fn(arguments(L, entry.name));
        if (!lua_checkstack(L, static_cast<int>(results.size()) + 1))
            throw error(entry.name + ": too many results");
        for (const value& v : results) push_value(L, v);
        return static_cast<int>(results.size());
    } catch (const std::exception& e) {
        rt.callback_exception = std::current_exception();
        lua_settop(L, base);
        luaL_where(L, 1);
        lua_pushstring(L, e.what());
    } catch (...) {
        rt.callback_exception = std::current_exception();
        lua_settop(L, base);
        luaL_where(L, 1);
        lua_pushstring(L, (entry.name + ": unknown C++ exception").c_str());
    }
    lua_concat(L, 2);
    rt.callback_message = lua_tostring(L, -1);
    return -1;
}

int trampoline(lua_State* L) {
    auto* entry = static_cast<callback_entry*>(lua_touserdata(L, lua_upvalueindex(1)));
    const int results = invoke(L, *entry);
    if (results < 0) return lua_error(L);
    return results;
}

int collect_handle(lua_State* L) {
    auto* object = static_cast<object_ptr*>(lua_touserdata(L, 1));
    if (object != nullptr) object->~object_ptr();
    return 0;
}

}  // namespace

void push_callback(lua_State* L, callback_entry& entry) {
    lua_pushlightuserdata(L, &entry);
    lua_pushcclosure(L, trampoline, 1);
}

void push_value(lua_State* L, const value& v) {
    if (std::holds_alternative<std::monostate>(v))
        lua_pushnil(L);
    else if (const bool* b = std::get_if<bool>(&v))
        lua_pushboolean(L, *b ? 1 : 0);
    else if (const auto* i = std::get_if<std::int64_t>(&v))
        lua_pushinteger(L, static_cast<lua_Integer>(*i));
    else if (const double* d = std::get_if<double>(&v))
        lua_pushnumber(L, *d);
    else if (const auto* s = std::get_if<std::string>(&v))
        lua_pushlstring(L, s->data(), s->size());
    else {
        const handle& h = std::get<handle>(v);
        if (luaL_getmetatable(L, h.type.c_str()) != LUA_TTABLE) {
            lua_pop(L, 1);
            throw error("lua: handle type '" + h.type + "' is not defined");
        }
        void* block = lua_newuserdatauv(L, sizeof(object_ptr), 0);
        new (block) object_ptr(h.object);
        lua_rotate(L, -2, 1);
        lua_setmetatable(L, -2);
    }
}

value to_value(lua_State* L, int index) {
    index = lua_absindex(L, index);
    switch (lua_type(L, index)) {
        case LUA_TBOOLEAN:
            return lua_toboolean(L, index) != 0;
        case LUA_TNUMBER:
            if (lua_isinteger(L, index)) return static_cast<std::int64_t>(lua_tointeger(L, index));
            return static_cast<double>(lua_tonumber(L, index));
        case LUA_TSTRING: {
            std::size_t size = 0;
            const char* s = lua_tolstring(L, index, &size);
            return std::string(s, size);
        }
        case LUA_TUSERDATA: {
            if (!lua_getmetatable(L, index)) return {};
            lua_getfield(L, -1, "__name");
            value v;
            if (lua_type(L, -1) == LUA_TSTRING) {
                const std::string type = lua_tostring(L, -1);
                if (void* p = luaL_testudata(L, index, type.c_str()))
                    v = handle{type, *static_cast<object_ptr*>(p)};
            }
            lua_pop(L, 2);
            return v;
        }
        default:
            return {};
    }
}

int arguments::size() const { return lua_gettop(L_); }
bool arguments::is_nil(int index) const { return lua_isnoneornil(L_, index); }

void arguments::wrong_type(int index, const char* expected) const {
    throw error("bad argument #" + std::to_string(index) + " to '" + std::string(function_) +
                "' (" + expected + " expected, got " + luaL_typename(L_, index) + ")");
}

double arguments::number(int index) const {
    if (lua_type(L_, index) != LUA_TNUMBER) wrong_type(index, "number");
    return lua_tonumber(L_, index);
}

std::int64_t arguments::integer(int index) const {
    if (lua_type(L_, index) != LUA_TNUMBER) wrong_type(index, "integer");
    int exact = 0;
    const lua_Integer i = lua_tointegerx(L_, index, &exact);
    if (!exact) wrong_type(index, "integer");
    return static_cast<std::int64_t>(i);
}

bool arguments::boolean(int index) const {
    if (lua_type(L_, index) != LUA_TBOOLEAN) wrong_type(index, "boolean");
    return lua_toboolean(L_, index) != 0;
}

std::string arguments::string(int index) const {
    if (lua_type(L_, index) != LUA_TSTRING) wrong_type(index, "string");
    std::size_t size = 0;
    const char* s = lua_tolstring(L_, index, &size);
    return std::string(s, size);
}

std::shared_ptr<void> arguments::handle_object(int index, const std::string& type) const {
    void* p = luaL_testudata(L_, index, type.c_str());
    if (p == nullptr) wrong_type(index, type.c_str());
    return *static_cast<object_ptr*>(p);
}

void state::define_handle_type(const std::string& type,
                               const std::map<std::string, callback>& methods) {
    stack_guard guard(L_);
    if (!luaL_newmetatable(L_, type.c_str()))
        throw error("lua: handle type '" + type + "' defined twice");
    lua_pushcfunction(L_, collect_handle);
    lua_setfield(L_, -2, "__gc");
    lua_pushstring(L_, ("a " + type + " handle").c_str());
    lua_setfield(L_, -2, "__metatable");
    lua_newtable(L_);
    for (const auto& [name, fn] : methods) {
        push_function(fn);
        rt_->callbacks.back().name = type + ":" + name;
        lua_setfield(L_, -2, name.c_str());
    }
    lua_setfield(L_, -2, "__index");
}

}  // namespace triaxcal::lua
